// The store: migrations, transactions, a model written whole or not at all, jobs as rows.
#include <gtest/gtest.h>

#include "common/error.h"
#include "model_pages_check.h"
#include "store/content_hash.h"
#include "store/database.h"
#include "store/migrations.h"
#include "store/sqlite_store.h"
#include "support/test_paths.h"

namespace vp::server {
namespace {

using test::small_analysis;
using test::small_comparer;

// Every stored signature row, as the index loads them.
std::vector<SignatureRow> signatures(Store& store) {
  std::vector<SignatureRow> all;
  store.visit_signatures(2, [&](std::vector<SignatureRow>& rows) {
    EXPECT_LE(rows.size(), 2u);
    for (auto& row : rows) all.push_back(std::move(row));
  });
  return all;
}

TEST(Migrations, ApplyOnceAndRecordTheVersion) {
  Database db(":memory:");
  EXPECT_EQ(schema_version(db), 0);
  const int version = apply_migrations(db);
  EXPECT_EQ(version, embedded_migrations().back().version);
  EXPECT_EQ(apply_migrations(db), version);  // idempotent
  db.prepare("SELECT count(*) FROM models").step();
}

TEST(Migrations, RefuseADatabaseNewerThanTheServer) {
  Database db(":memory:");
  db.execute("PRAGMA user_version = 999");
  EXPECT_THROW(apply_migrations(db), Error);
}

TEST(Migrations, AFailingMigrationLeavesNoTrace) {
  Database db(":memory:");
  const Migration broken[] = {
      {1, "001_a.sql", "CREATE TABLE a (x INTEGER);"},
      {2, "002_b.sql", "CREATE TABLE b (x INTEGER); SELECT nonsense FROM;"}};
  EXPECT_THROW(apply_migrations(db, broken), Error);
  EXPECT_EQ(schema_version(db), 1);
  EXPECT_THROW(db.prepare("SELECT * FROM b"), Error);  // rolled back with its migration
}

/// A model row as the first schema has it, id 0123456789abcdef.
void insert_old_model(Database& db) {
  db.execute(
      "INSERT INTO models (id, name, content_hash, format, file_size, triangles, vertices, area, "
      "input_triangles, degenerate_dropped, center_x, center_y, center_z, radius, viewpoints, "
      "width, height, h_o, h_o_given_v, i_vo) VALUES ('0123456789abcdef', 'old', 'h', 'obj', 1, "
      "12, 8, 1, 12, 0, 0, 0, 0, 1, 12, 16, 16, 1, 0.5, 0.5)");
}

TEST(Migrations, Version2KeepsTheVertexValuesOfEarlierModels) {
  const auto path = (vp::test::temporary_directory("store") / "v1.db").string();
  {
    Database db(path);
    EXPECT_EQ(apply_migrations(db, embedded_migrations().first(1)), 1);
    insert_old_model(db);
    db.prepare("INSERT INTO vertex_values (model_id, kind, vals) VALUES (?, 'ao', ?)")
        .bind(1, std::string_view("0123456789abcdef"))
        .bind_blob(2, doubles_to_blob(std::vector<double>(8, 0.25)))
        .run();
  }
  SqliteStore store(path);  // applies 002, which rebuilds vertex_values
  EXPECT_EQ(*store.vertex_values("0123456789abcdef", "ao"), std::vector<double>(8, 0.25));
  EXPECT_FALSE(store.vertex_values("0123456789abcdef", "pmi"));
  EXPECT_FALSE(store.viewpoint_values("0123456789abcdef", "unstability"));
  EXPECT_FALSE(store.tour("0123456789abcdef", "guided"));
  EXPECT_TRUE(store.delete_model("0123456789abcdef"));  // the rebuilt table still cascades
  EXPECT_FALSE(store.vertex_values("0123456789abcdef", "ao"));
}

// A database of version 2 upgrades to the descriptor record losing nothing: the old spheres stay
// (legacy_descriptors) until a reanalysis job writes the record, which then replaces them.
TEST(Migrations, Version3QueuesModelsWithoutADescriptorRecord) {
  const auto path = (vp::test::temporary_directory("store") / "v2-descriptors.db").string();
  {
    Database db(path);
    EXPECT_EQ(apply_migrations(db, embedded_migrations().first(2)), 2);
    insert_old_model(db);
    db.prepare(
          "INSERT INTO descriptors (model_id, vmi_sphere, saliency_sphere, features) "
          "VALUES ('0123456789abcdef', ?, ?, ?)")
        .bind_blob(1, doubles_to_blob(std::vector<double>(12, 0.5)))
        .bind_blob(2, doubles_to_blob(std::vector<double>(12, 2.0)))
        .bind_blob(3, doubles_to_blob(std::vector<double>(4, 1.0)))
        .run();
  }
  SqliteStore store(path);  // applies 003 and on
  EXPECT_TRUE(store.find_model("0123456789abcdef"));
  EXPECT_FALSE(store.descriptor("0123456789abcdef"));
  EXPECT_TRUE(signatures(store).empty());
  const auto waiting = store.models_without_descriptor();
  ASSERT_EQ(waiting.size(), 1u);
  const JobRecord job = store.create_reanalysis_job(waiting.front());
  EXPECT_EQ(store.find_job(job.id)->kind, JobKind::reanalyze);
  EXPECT_EQ(store.active_reanalysis("0123456789abcdef")->id, job.id);
  EXPECT_FALSE(store.active_job_for_hash("h"));  // a reanalysis is no upload of that content
  const ModelAnalysis analysis = small_analysis(12);
  store.complete_reanalysis(job.id, "0123456789abcdef", analysis, "key");
  EXPECT_TRUE(store.descriptor("0123456789abcdef"));
  EXPECT_TRUE(store.models_without_descriptor().empty());
  EXPECT_EQ(store.find_job(job.id)->state, JobState::done);
  EXPECT_FALSE(store.active_reanalysis("0123456789abcdef"));
  EXPECT_TRUE(store.viewpoint_values("0123456789abcdef", "unstability"));
  EXPECT_EQ(store.recent_jobs(10).front().id, job.id);
}

TEST(Store, SignaturesAreReplacedInPlace) {
  SqliteStore store(":memory:");
  const std::vector<std::byte> file(10);
  const ModelAnalysis analysis = small_analysis(12);
  const JobRecord job = store.create_job("0123456789abcdef", "a", "hash", "obj", file);
  store.complete_job(job.id, model_record("0123456789abcdef", "a", "hash", 10, analysis), file,
                     analysis, "old key");
  HarmonicSignature changed = analysis.signature;
  changed.coefficients[1] += 1;
  store.replace_signature("0123456789abcdef", changed, "new key");
  const auto rows = signatures(store);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].signature_key, "new key");
  EXPECT_EQ(decode_signature(rows[0].signature).coefficients, changed.coefficients);
}

TEST(Migrations, Version5GivesEarlierModelsTheAxisTheirPicturesWereDrawnWith) {
  const auto path = (vp::test::temporary_directory("store") / "v2.db").string();
  {
    Database db(path);
    EXPECT_EQ(apply_migrations(db, embedded_migrations().first(2)), 2);
    insert_old_model(db);
    db.execute(
        "INSERT INTO jobs (model_id, name, content_hash, format_hint, state) "
        "VALUES ('fedcba9876543210', 'waiting', 'h2', 'stl', 'pending')");
  }
  SqliteStore store(path);
  // Thumbnails were drawn with +Z up before the axis existed.
  EXPECT_EQ(store.find_model("0123456789abcdef")->up_axis, "+Z");
  const auto pending = store.find_job(1);
  ASSERT_TRUE(pending);
  EXPECT_EQ(pending->kind, JobKind::ingest);
  EXPECT_FALSE(pending->up_axis);  // its format's convention when it runs
  EXPECT_EQ(pending->state, JobState::pending);
  EXPECT_EQ(store.requeue_unfinished_jobs(), std::vector<std::int64_t>{1});
  // The rebuilt table keeps counting ids after the old ones, and its CHECKs hold.
  const std::vector<std::byte> file(4, std::byte{1});
  EXPECT_GT(store.create_job("1111111111111111", "n", "h3", "obj", file, "+Y").id, 1);
  EXPECT_THROW(store.create_job("2222222222222222", "n", "h4", "obj", file, "sideways"), Error);
  EXPECT_TRUE(store.active_job_for_hash("h2"));
  EXPECT_EQ(store.model_count(), 1u);
}

TEST(Store, UpAxisIsStoredChangedAndGuardsTheThumbnail) {
  SqliteStore store(":memory:");
  const std::vector<std::byte> file(10, std::byte{1});
  const JobRecord job = store.create_job("0123456789abcdef", "cube", "hash", "obj", file, "-X");
  EXPECT_EQ(store.find_job(job.id)->up_axis, "-X");
  ModelAnalysis analysis = small_analysis(12);
  analysis.up_axis = UpAxis::minus_x;
  store.complete_job(job.id, model_record("0123456789abcdef", "cube", "hash", 10, analysis), file,
                     analysis, "key");
  EXPECT_EQ(store.find_model("0123456789abcdef")->up_axis, "-X");
  EXPECT_TRUE(store.set_up_axis("0123456789abcdef", "+Y"));
  EXPECT_FALSE(store.set_up_axis("ffffffffffffffff", "+Y"));
  EXPECT_THROW(store.set_up_axis("0123456789abcdef", "up"), Error);  // the column's CHECK
  EXPECT_EQ(store.find_model("0123456789abcdef")->up_axis, "+Y");
  EXPECT_TRUE(store.rename_model("0123456789abcdef", "box"));
  EXPECT_EQ(store.find_model("0123456789abcdef")->name, "box");

  // A thumbnail drawn for an axis the model no longer has is not stored.
  const std::vector<std::uint8_t> png_x(5, 1), png_y(5, 2);
  EXPECT_FALSE(store.replace_thumbnail("0123456789abcdef", png_x, "-X"));
  EXPECT_TRUE(store.replace_thumbnail("0123456789abcdef", png_y, "+Y"));
  EXPECT_EQ(store.thumbnail("0123456789abcdef")->size(), 5u);
  EXPECT_EQ((*store.thumbnail("0123456789abcdef"))[0], std::byte{2});

  // One pending thumbnail job per model; ingestion lookups never see it.
  const ModelRecord model = *store.find_model("0123456789abcdef");
  const JobRecord first = store.thumbnail_job(model);
  EXPECT_EQ(first.kind, JobKind::thumbnail);
  EXPECT_EQ(store.thumbnail_job(model).id, first.id);
  EXPECT_FALSE(store.active_job_for_hash("hash"));
  EXPECT_EQ(store.last_done_job_for_model("0123456789abcdef")->id, job.id);
  store.mark_job_running(first.id);
  EXPECT_NE(store.thumbnail_job(model).id, first.id) << "a running job has read the axis already";
}

TEST(Transaction, RollsBackUnlessCommitted) {
  Database db(":memory:");
  db.execute("CREATE TABLE t (x INTEGER)");
  {
    Transaction transaction(db);
    db.execute("INSERT INTO t VALUES (1)");
  }
  auto count = db.prepare("SELECT count(*) FROM t");
  count.step();
  EXPECT_EQ(count.column_int(0), 0);
  {
    Transaction transaction(db);
    db.execute("INSERT INTO t VALUES (1)");
    transaction.commit();
  }
  auto after = db.prepare("SELECT count(*) FROM t");
  after.step();
  EXPECT_EQ(after.column_int(0), 1);
}

TEST(Blobs, DoublesRoundTripExactly) {
  const std::vector<double> values{0.0, -1.5, 1e-300, 3.141592653589793, 1e300};
  EXPECT_EQ(blob_to_doubles(doubles_to_blob(values)), values);
  EXPECT_TRUE(blob_to_doubles(doubles_to_blob({})).empty());
  const std::vector<std::byte> odd(7);
  EXPECT_THROW(blob_to_doubles(odd), Error);
}

TEST(ContentHash, KnownDigestAndIds) {
  // SHA-1("abc") from FIPS 180-2.
  const std::string abc = "abc";
  EXPECT_EQ(content_hash(std::as_bytes(std::span(abc.data(), abc.size()))),
            "a9993e364706816aba3e25717850c26c9cd0d89d");
  EXPECT_EQ(model_id_for_hash("a9993e364706816aba3e25717850c26c9cd0d89d"), "a9993e364706816a");
  EXPECT_TRUE(is_model_id("a9993e364706816a"));
  EXPECT_FALSE(is_model_id("A9993E364706816A"));
  EXPECT_FALSE(is_model_id("../../etc/passwd"));
  EXPECT_FALSE(is_model_id(""));
}

TEST(Store, ModelsAreListedInPagesOldestFirst) {
  SqliteStore store(":memory:");
  test::expect_pages_cover_the_models(store, 23);
}

TEST(Store, CompleteJobWritesTheModelAndAllItsRows) {
  SqliteStore store(":memory:");
  const std::vector<std::byte> file(100, std::byte{7});
  const JobRecord job = store.create_job("0123456789abcdef", "cube", "hash", "obj", file);
  EXPECT_EQ(store.find_job(job.id)->state, JobState::pending);
  const ModelAnalysis analysis = small_analysis(12);
  store.mark_job_running(job.id);
  store.complete_job(job.id, model_record("0123456789abcdef", "cube", "hash", 100, analysis), file,
                     analysis, "key");
  const auto model = store.find_model("0123456789abcdef");
  ASSERT_TRUE(model);
  EXPECT_EQ(model->name, "cube");
  EXPECT_EQ(model->triangles, 12);
  const auto stored = store.descriptor(model->id);
  ASSERT_TRUE(stored);
  EXPECT_EQ(encode_descriptor(stored->descriptor), encode_descriptor(analysis.descriptor));
  EXPECT_EQ(encode_signature(stored->signature), encode_signature(analysis.signature));
  EXPECT_EQ(stored->signature_key, "key");
  ASSERT_EQ(signatures(store).size(), 1u);
  EXPECT_TRUE(store.models_without_descriptor().empty());
  EXPECT_EQ(store.best_views(model->id).size(), 2u);
  EXPECT_EQ(store.best_views(model->id)[1].viewpoint, 7u);
  EXPECT_EQ(store.thumbnail(model->id)->size(), 4u);
  EXPECT_EQ(*store.original_file(model->id), file);
  EXPECT_EQ(*store.vertex_values(model->id, "ao"), analysis.vertex_ao);
  EXPECT_EQ(*store.vertex_values(model->id, "pmi"), analysis.vertex_pmi);
  const auto unstability = analysis.descriptor.sphere(SphereKind::unstability);
  EXPECT_EQ(*store.viewpoint_values(model->id, "unstability"),
            std::vector<double>(unstability.begin(), unstability.end()));
  EXPECT_EQ(*store.tour(model->id, "guided"), analysis.guided_tour);
  EXPECT_EQ(*store.tour(model->id, "exploratory"), analysis.exploratory_tour);
  const auto done = store.find_job(job.id);
  EXPECT_EQ(done->state, JobState::done);
  EXPECT_EQ(done->progress, 1.0);
  EXPECT_FALSE(store.job_upload(job.id));  // the upload is dropped once stored
}

TEST(Store, AFailedWriteLeavesNoPartialModel) {
  const auto path = (vp::test::temporary_directory("store") / "partial.db").string();
  SqliteStore store(path);
  {
    // A second connection plants a failure in the last insert of complete_job.
    Database other(path);
    other.execute(
        "CREATE TRIGGER fail_ao BEFORE INSERT ON vertex_values WHEN NEW.kind = 'ao' "
        "BEGIN SELECT RAISE(ABORT, 'disk on fire'); END;");
  }
  const std::vector<std::byte> file(10);
  const ModelAnalysis analysis = small_analysis(12);
  const JobRecord job = store.create_job("fedcba9876543210", "b", "hash", "obj", file);
  store.mark_job_running(job.id);
  EXPECT_THROW(
      store.complete_job(job.id, model_record("fedcba9876543210", "b", "hash", 10, analysis), file,
                         analysis, "key"),
      Error);
  EXPECT_FALSE(store.find_model("fedcba9876543210"));
  EXPECT_FALSE(store.descriptor("fedcba9876543210"));
  EXPECT_FALSE(store.thumbnail("fedcba9876543210"));
  EXPECT_FALSE(store.vertex_values("fedcba9876543210", "saliency"));
  EXPECT_TRUE(store.best_views("fedcba9876543210").empty());
  EXPECT_EQ(store.find_job(job.id)->state, JobState::running);  // resumes at the next start
  EXPECT_TRUE(store.job_upload(job.id));
  EXPECT_EQ(store.model_count(), 0u);
}

TEST(Store, DeleteRemovesEveryRow) {
  SqliteStore store(":memory:");
  const std::vector<std::byte> file(10);
  const ModelAnalysis analysis = small_analysis(12);
  const JobRecord job = store.create_job("0123456789abcdef", "a", "hash", "obj", file);
  store.complete_job(job.id, model_record("0123456789abcdef", "a", "hash", 10, analysis), file,
                     analysis, "key");
  EXPECT_TRUE(store.delete_model("0123456789abcdef"));
  EXPECT_FALSE(store.delete_model("0123456789abcdef"));
  EXPECT_FALSE(store.descriptor("0123456789abcdef"));
  EXPECT_FALSE(store.thumbnail("0123456789abcdef"));
  EXPECT_FALSE(store.original_file("0123456789abcdef"));
  EXPECT_FALSE(store.vertex_values("0123456789abcdef", "saliency"));
  EXPECT_FALSE(store.vertex_values("0123456789abcdef", "pmi"));
  EXPECT_FALSE(store.viewpoint_values("0123456789abcdef", "unstability"));
  EXPECT_FALSE(store.tour("0123456789abcdef", "guided"));
  EXPECT_TRUE(store.best_views("0123456789abcdef").empty());
  EXPECT_TRUE(signatures(store).empty());
}

TEST(Store, UnfinishedJobsAreRequeuedOnReopen) {
  const auto path = (vp::test::temporary_directory("store") / "jobs.db").string();
  std::int64_t running = 0, pending = 0, failed = 0;
  {
    SqliteStore store(path);
    const std::vector<std::byte> file(10);
    running = store.create_job("0000000000000001", "r", "h1", "obj", file).id;
    pending = store.create_job("0000000000000002", "p", "h2", "obj", file).id;
    failed = store.create_job("0000000000000003", "f", "h3", "obj", file).id;
    store.mark_job_running(running);
    store.fail_job(failed, "bad mesh");
  }
  SqliteStore reopened(path);
  const auto ids = reopened.requeue_unfinished_jobs();
  EXPECT_EQ(ids, (std::vector<std::int64_t>{running, pending}));
  EXPECT_EQ(reopened.find_job(running)->state, JobState::pending);
  EXPECT_EQ(reopened.find_job(failed)->state, JobState::failed);
  EXPECT_EQ(*reopened.find_job(failed)->error, "bad mesh");
  EXPECT_TRUE(reopened.job_upload(pending));
  EXPECT_FALSE(reopened.job_upload(failed));
  const auto counts = reopened.job_counts();
  EXPECT_EQ(counts.at("pending"), 2);
  EXPECT_EQ(counts.at("failed"), 1);
  EXPECT_EQ(counts.at("running"), 0);
}

TEST(Store, ActiveJobForHashFindsOnlyUnfinishedOnes) {
  SqliteStore store(":memory:");
  const std::vector<std::byte> file(10);
  const auto job = store.create_job("0000000000000001", "r", "h1", "obj", file);
  EXPECT_EQ(store.active_job_for_hash("h1")->id, job.id);
  store.fail_job(job.id, "no");
  EXPECT_FALSE(store.active_job_for_hash("h1"));
}

}  // namespace
}  // namespace vp::server
