#include "store/postgres_store.h"

#include <algorithm>
#include <cstring>
#include <limits>

#include "common/error.h"
#include "store/database.h"
#include "store/postgres_migrations.h"

namespace vp::server {
namespace {

constexpr const char* kModelColumns =
    "id, name, content_hash, format, created_at, file_size, triangles, vertices, area, "
    "input_triangles, degenerate_dropped, center_x, center_y, center_z, radius, viewpoints, width, "
    "height, h_o, h_o_given_v, i_vo, up_axis";

constexpr const char* kJobColumns =
    "id, model_id, name, content_hash, format_hint, state, progress, error, kind, up_axis";

ModelRecord read_model(const pqxx::row& r) {
  ModelRecord m;
  m.id = r[0].as<std::string>();
  m.name = r[1].as<std::string>();
  m.content_hash = r[2].as<std::string>();
  m.format = r[3].as<std::string>();
  m.created_at = r[4].as<std::string>();
  m.file_size = r[5].as<std::int64_t>();
  m.triangles = r[6].as<std::int64_t>();
  m.vertices = r[7].as<std::int64_t>();
  m.area = r[8].as<double>();
  m.input_triangles = r[9].as<std::int64_t>();
  m.degenerate_dropped = r[10].as<std::int64_t>();
  m.center = {r[11].as<double>(), r[12].as<double>(), r[13].as<double>()};
  m.radius = r[14].as<double>();
  m.viewpoints = r[15].as<int>();
  m.width = r[16].as<int>();
  m.height = r[17].as<int>();
  m.totals = {r[18].as<double>(), r[19].as<double>(), r[20].as<double>()};
  m.up_axis = r[21].as<std::string>();
  return m;
}

JobRecord read_job(const pqxx::row& r) {
  JobRecord j;
  j.id = r[0].as<std::int64_t>();
  j.model_id = r[1].as<std::string>();
  j.name = r[2].as<std::string>();
  j.content_hash = r[3].as<std::string>();
  j.format_hint = r[4].as<std::string>();
  j.state = parse_job_state(r[5].as<std::string>());
  j.progress = r[6].as<double>();
  if (!r[7].is_null()) j.error = r[7].as<std::string>();
  j.kind = parse_job_kind(r[8].as<std::string>());
  if (!r[9].is_null()) j.up_axis = r[9].as<std::string>();
  return j;
}

pqxx::binarystring bytea(std::span<const std::byte> bytes) {
  return pqxx::binarystring(bytes.data(), bytes.size());
}

pqxx::binarystring bytea(const std::vector<std::uint8_t>& bytes) {
  return pqxx::binarystring(bytes.data(), bytes.size());
}

std::vector<std::byte> read_bytes(const pqxx::field& field) {
  const pqxx::binarystring b(field);
  const auto* data = reinterpret_cast<const std::byte*>(b.data());
  return {data, data + b.size()};
}

std::vector<std::uint8_t> read_unsigned(const pqxx::field& field) {
  const pqxx::binarystring b(field);
  return {b.data(), b.data() + b.size()};
}

std::vector<double> unstability_values(const Descriptor& d) {
  const auto values = d.sphere(SphereKind::unstability);
  return {values.begin(), values.end()};
}

std::string model_query(const std::string& tail) {
  return std::string("SELECT ") + kModelColumns + " FROM models " + tail;
}

std::string job_query(const std::string& tail) {
  return std::string("SELECT ") + kJobColumns + " FROM jobs " + tail;
}

}  // namespace

PostgresStore::PostgresStore(const std::string& url, std::size_t connections)
    : pool_(url, connections), probe_(url, 1) {
  pool_.run([](pqxx::connection& c) { apply_postgres_migrations(c); });
  pool_.transact([&](pqxx::work& w) {
    for (const auto& row :
         w.exec("SELECT id FROM models WHERE id NOT IN (SELECT model_id FROM model_geometry)")) {
      missing_geometry_.insert(row[0].as<std::string>());
    }
  });
}

PostgresStore::~PostgresStore() = default;

void PostgresStore::note_geometry(const std::string& id, bool stored) {
  std::lock_guard lock(missing_geometry_mutex_);
  if (stored) {
    missing_geometry_.erase(id);
  } else {
    missing_geometry_.insert(id);
  }
}

bool PostgresStore::geometry_stored(const std::string& id) const {
  std::lock_guard lock(missing_geometry_mutex_);
  return !missing_geometry_.contains(id);
}

std::size_t PostgresStore::check_health() {
  std::size_t count = 0;
  try {
    probe_.transact([&](pqxx::work& w) {
      count = w.exec1("SELECT count(*) FROM models")[0].as<std::size_t>();
    });
  } catch (const Error& e) {
    throw Error(ErrorCode::unavailable, std::string("store failing: ") + e.what());
  }
  return count;
}

StoreErrorCounts PostgresStore::error_counts() const {
  StoreErrorCounts counts = pool_.error_counts();
  counts += probe_.error_counts();
  return counts;
}

std::optional<ModelRecord> PostgresStore::find_model(const std::string& id) {
  std::optional<ModelRecord> model;
  pool_.transact([&](pqxx::work& w) {
    const auto r = w.exec_params(model_query("WHERE id = $1"), id);
    if (!r.empty()) model = read_model(r[0]);
  });
  return model;
}

std::vector<ModelRecord> PostgresStore::list_models(const ModelListing& listing) {
  // Every parameter is always bound (PostgreSQL must type each one); the planner drops the
  // conditions their values make true.
  const std::string after_at = listing.after ? listing.after->created_at : "";
  const std::string after_id = listing.after ? listing.after->id : "";
  const auto limit = static_cast<std::int64_t>(
      std::min<std::size_t>(listing.limit, std::numeric_limits<std::int64_t>::max()));
  std::vector<ModelRecord> models;
  pool_.transact([&](pqxx::work& w) {
    const auto rows = w.exec_params(
        model_query("WHERE ($1 = '' OR (created_at, id) > ($1, $2)) "
                    "AND strpos(lower(name), lower($3)) > 0 ORDER BY created_at, id LIMIT $4"),
        after_at, after_id, listing.name, limit);
    for (const auto& row : rows) {
      models.push_back(read_model(row));
    }
  });
  return models;
}

std::size_t PostgresStore::model_count() {
  std::size_t count = 0;
  pool_.transact(
      [&](pqxx::work& w) { count = w.exec1("SELECT count(*) FROM models")[0].as<std::size_t>(); });
  return count;
}

bool PostgresStore::delete_model(const std::string& id) {
  bool deleted = false;
  pool_.transact([&](pqxx::work& w) {
    deleted = w.exec_params("DELETE FROM models WHERE id = $1", id).affected_rows() > 0;
  });
  if (deleted) note_geometry(id, true);
  return deleted;
}

std::optional<StoredDescriptor> PostgresStore::descriptor(const std::string& id) {
  std::optional<StoredDescriptor> stored;
  pool_.transact([&](pqxx::work& w) {
    const auto r = w.exec_params(
        "SELECT d.record, s.signature, s.signature_key FROM descriptors d "
        "JOIN signatures s ON s.model_id = d.model_id WHERE d.model_id = $1",
        id);
    if (r.empty()) return;
    stored = StoredDescriptor{decode_descriptor(read_unsigned(r[0][0])),
                              decode_signature(read_unsigned(r[0][1])), r[0][2].as<std::string>()};
  });
  return stored;
}

std::optional<Descriptor> PostgresStore::descriptor_record(const std::string& id) {
  std::optional<Descriptor> record;
  pool_.transact([&](pqxx::work& w) {
    const auto r = w.exec_params("SELECT record FROM descriptors WHERE model_id = $1", id);
    if (!r.empty()) record = decode_descriptor(read_unsigned(r[0][0]));
  });
  return record;
}

void PostgresStore::visit_signatures(std::size_t batch,
                                     const std::function<void(std::vector<SignatureRow>&)>& visit) {
  // Keyset pages by seq: no cursor held open across the visits.
  std::int64_t after = 0;
  while (true) {
    std::vector<SignatureRow> rows;
    pool_.transact([&](pqxx::work& w) {
      for (const auto& row :
           w.exec_params("SELECT s.seq, s.model_id, m.name, s.signature, s.signature_key "
                         "FROM signatures s JOIN models m ON m.id = s.model_id "
                         "WHERE s.seq > $1 ORDER BY s.seq LIMIT $2",
                         after, static_cast<std::int64_t>(batch))) {
        after = row[0].as<std::int64_t>();
        rows.push_back({row[1].as<std::string>(), row[2].as<std::string>(), read_unsigned(row[3]),
                        row[4].as<std::string>()});
      }
    });
    if (rows.empty()) return;
    const bool last = rows.size() < batch;
    visit(rows);
    if (last) return;
  }
}

void PostgresStore::replace_signature(const std::string& id, const HarmonicSignature& signature,
                                      const std::string& key) {
  pool_.transact([&](pqxx::work& w) {
    w.exec_params("UPDATE signatures SET signature = $1, signature_key = $2 WHERE model_id = $3",
                  bytea(encode_signature(signature)), key, id);
  });
}

std::vector<ModelRecord> PostgresStore::models_without_descriptor() {
  std::vector<ModelRecord> models;
  pool_.transact([&](pqxx::work& w) {
    for (const auto& row : w.exec(model_query("WHERE id NOT IN (SELECT model_id FROM descriptors) "
                                              "ORDER BY created_at, id"))) {
      models.push_back(read_model(row));
    }
  });
  return models;
}

std::vector<BestView> PostgresStore::best_views(const std::string& id) {
  std::vector<BestView> views;
  pool_.transact([&](pqxx::work& w) {
    for (const auto& r : w.exec_params("SELECT viewpoint_id, x, y, z, vmi_merged, ratio FROM "
                                       "best_views WHERE model_id = $1 ORDER BY rank",
                                       id)) {
      views.push_back({r[0].as<std::uint32_t>(),
                       {r[1].as<double>(), r[2].as<double>(), r[3].as<double>()},
                       r[4].as<double>(),
                       r[5].as<double>()});
    }
  });
  return views;
}

namespace {

std::optional<std::vector<std::byte>> one_blob(PostgresPool& pool, const std::string& sql,
                                               const std::string& id) {
  std::optional<std::vector<std::byte>> blob;
  pool.transact([&](pqxx::work& w) {
    const auto r = w.exec_params(sql, id);
    if (!r.empty() && !r[0][0].is_null()) blob = read_bytes(r[0][0]);
  });
  return blob;
}

std::optional<std::vector<double>> values(PostgresPool& pool, const std::string& table,
                                          const std::string& id, const std::string& kind) {
  std::optional<std::vector<double>> vals;
  pool.transact([&](pqxx::work& w) {
    const auto r =
        w.exec_params("SELECT vals FROM " + table + " WHERE model_id = $1 AND kind = $2", id, kind);
    if (!r.empty()) vals = blob_to_doubles(read_bytes(r[0][0]));
  });
  return vals;
}

}  // namespace

std::optional<std::vector<std::byte>> PostgresStore::thumbnail(const std::string& id) {
  return one_blob(pool_, "SELECT png FROM thumbnails WHERE model_id = $1", id);
}

std::optional<std::vector<std::byte>> PostgresStore::original_file(const std::string& id) {
  return one_blob(pool_, "SELECT bytes FROM model_files WHERE model_id = $1", id);
}

std::optional<std::vector<double>> PostgresStore::vertex_values(const std::string& id,
                                                                const std::string& kind) {
  return values(pool_, "vertex_values", id, kind);
}

std::optional<std::vector<double>> PostgresStore::viewpoint_values(const std::string& id,
                                                                   const std::string& kind) {
  return values(pool_, "viewpoint_values", id, kind);
}

std::optional<std::vector<std::uint32_t>> PostgresStore::tour(const std::string& id,
                                                              const std::string& kind) {
  std::vector<std::uint32_t> path;
  pool_.transact([&](pqxx::work& w) {
    for (const auto& r : w.exec_params(
             "SELECT viewpoint_id FROM tours WHERE model_id = $1 AND kind = $2 ORDER BY step", id,
             kind)) {
      path.push_back(r[0].as<std::uint32_t>());
    }
  });
  if (path.empty()) return std::nullopt;
  return path;
}

bool PostgresStore::set_up_axis(const std::string& id, const std::string& up_axis) {
  bool changed = false;
  pool_.transact([&](pqxx::work& w) {
    changed =
        w.exec_params("UPDATE models SET up_axis = $1 WHERE id = $2", up_axis, id).affected_rows() >
        0;
  });
  return changed;
}

bool PostgresStore::rename_model(const std::string& id, const std::string& name) {
  bool changed = false;
  pool_.transact([&](pqxx::work& w) {
    changed =
        w.exec_params("UPDATE models SET name = $1 WHERE id = $2", name, id).affected_rows() > 0;
  });
  return changed;
}

bool PostgresStore::replace_thumbnail(const std::string& id, std::span<const std::uint8_t> png,
                                      const std::string& drawn_with) {
  bool changed = false;
  pool_.transact([&](pqxx::work& w) {
    changed = w.exec_params(
                   "UPDATE thumbnails SET png = $1 WHERE model_id = $2 AND "
                   "(SELECT up_axis FROM models WHERE id = $2) = $3",
                   bytea(std::as_bytes(png)), id, drawn_with)
                  .affected_rows() > 0;
  });
  return changed;
}

std::optional<std::vector<std::byte>> PostgresStore::geometry(
    const std::string& id, const std::function<std::vector<std::byte>()>& compute) {
  if (auto ply = one_blob(pool_, "SELECT ply FROM model_geometry WHERE model_id = $1", id)) {
    return ply;
  }
  if (!find_model(id)) return std::nullopt;
  // Stored before geometry was kept: computed here, the first writer's copy kept.
  std::vector<std::byte> ply = compute();
  pool_.transact([&](pqxx::work& w) {
    w.exec_params(
        "INSERT INTO model_geometry (model_id, ply) SELECT $1, $2 "
        "WHERE EXISTS (SELECT 1 FROM models WHERE id = $1) ON CONFLICT (model_id) DO NOTHING",
        id, bytea(ply));
  });
  auto stored = one_blob(pool_, "SELECT ply FROM model_geometry WHERE model_id = $1", id);
  if (stored) note_geometry(id, true);
  return stored;
}

JobRecord PostgresStore::create_job(const std::string& model_id, const std::string& name,
                                    const std::string& content_hash, const std::string& format_hint,
                                    std::span<const std::byte> upload, const std::string& up_axis,
                                    std::span<const std::byte> geometry) {
  JobRecord job;
  job.model_id = model_id;
  job.name = name;
  job.content_hash = content_hash;
  job.format_hint = format_hint;
  if (!up_axis.empty()) job.up_axis = up_axis;
  pool_.transact([&](pqxx::work& w) {
    job.id = w.exec_params1(
                  "INSERT INTO jobs (model_id, name, content_hash, format_hint, state, upload, "
                  "up_axis, geometry) VALUES ($1, $2, $3, $4, 'pending', $5, $6, "
                  "NULLIF($7, ''::bytea)) RETURNING id",
                  model_id, name, content_hash, format_hint, bytea(upload),
                  up_axis.empty() ? static_cast<const char*>(nullptr) : up_axis.c_str(),
                  bytea(geometry))[0]
                 .as<std::int64_t>();
    w.exec("NOTIFY jobs");
  });
  return job;
}

namespace {

JobRecord insert_model_job(pqxx::work& w, const ModelRecord& model, JobKind kind) {
  JobRecord job;
  job.id = w.exec_params1(
                "INSERT INTO jobs (model_id, name, content_hash, format_hint, state, kind) "
                "VALUES ($1, $2, $3, $4, 'pending', $5) RETURNING id",
                model.id, model.name, model.content_hash, model.format, to_string(kind))[0]
               .as<std::int64_t>();
  w.exec("NOTIFY jobs");
  job.model_id = model.id;
  job.name = model.name;
  job.content_hash = model.content_hash;
  job.format_hint = model.format;
  job.kind = kind;
  return job;
}

}  // namespace

JobRecord PostgresStore::create_reanalysis_job(const ModelRecord& model) {
  JobRecord job;
  pool_.transact([&](pqxx::work& w) { job = insert_model_job(w, model, JobKind::reanalyze); });
  return job;
}

JobRecord PostgresStore::thumbnail_job(const ModelRecord& model) {
  JobRecord job;
  pool_.transact([&](pqxx::work& w) {
    // One pending thumbnail job per model, also between nodes.
    w.exec_params("SELECT pg_advisory_xact_lock(hashtext($1))", "thumbnail:" + model.id);
    const auto pending = w.exec_params(job_query("WHERE model_id = $1 AND kind = 'thumbnail' AND "
                                                 "state = 'pending' ORDER BY id LIMIT 1"),
                                       model.id);
    job = pending.empty() ? insert_model_job(w, model, JobKind::thumbnail) : read_job(pending[0]);
  });
  return job;
}

std::optional<JobRecord> PostgresStore::find_job(std::int64_t id) {
  std::optional<JobRecord> job;
  pool_.transact([&](pqxx::work& w) {
    const auto r = w.exec_params(job_query("WHERE id = $1"), id);
    if (!r.empty()) job = read_job(r[0]);
  });
  return job;
}

std::vector<JobRecord> PostgresStore::recent_jobs(std::size_t limit) {
  std::vector<JobRecord> jobs;
  pool_.transact([&](pqxx::work& w) {
    for (const auto& r :
         w.exec_params(job_query("ORDER BY id DESC LIMIT $1"), static_cast<std::int64_t>(limit))) {
      jobs.push_back(read_job(r));
    }
  });
  return jobs;
}

namespace {

std::optional<JobRecord> one_job(PostgresPool& pool, const std::string& tail,
                                 const std::string& arg) {
  std::optional<JobRecord> job;
  pool.transact([&](pqxx::work& w) {
    const auto r = w.exec_params(job_query(tail), arg);
    if (!r.empty()) job = read_job(r[0]);
  });
  return job;
}

}  // namespace

std::optional<JobRecord> PostgresStore::active_reanalysis(const std::string& model_id) {
  return one_job(pool_,
                 "WHERE model_id = $1 AND kind = 'reanalyze' AND state IN ('pending', 'running') "
                 "ORDER BY id LIMIT 1",
                 model_id);
}

std::optional<JobRecord> PostgresStore::active_job_for_hash(const std::string& hash) {
  return one_job(pool_,
                 "WHERE content_hash = $1 AND kind = 'ingest' AND state IN ('pending', 'running') "
                 "ORDER BY id LIMIT 1",
                 hash);
}

std::optional<JobRecord> PostgresStore::last_done_job_for_model(const std::string& model_id) {
  return one_job(pool_,
                 "WHERE model_id = $1 AND kind = 'ingest' AND state = 'done' ORDER BY id DESC "
                 "LIMIT 1",
                 model_id);
}

std::vector<std::int64_t> PostgresStore::requeue_unfinished_jobs() {
  std::vector<std::int64_t> ids;
  pool_.transact([&](pqxx::work& w) {
    w.exec(
        "UPDATE jobs SET state = 'pending', progress = 0, lease_owner = NULL, lease_until = NULL "
        "WHERE state = 'running' AND (lease_until IS NULL OR lease_until < now())");
    for (const auto& r : w.exec("SELECT id FROM jobs WHERE state = 'pending' ORDER BY id")) {
      ids.push_back(r[0].as<std::int64_t>());
    }
  });
  return ids;
}

std::optional<std::vector<std::byte>> PostgresStore::job_upload(std::int64_t id) {
  return one_blob(pool_, "SELECT upload FROM jobs WHERE id = $1::bigint", std::to_string(id));
}

std::optional<std::vector<std::byte>> PostgresStore::job_geometry(std::int64_t id) {
  return one_blob(pool_, "SELECT geometry FROM jobs WHERE id = $1::bigint", std::to_string(id));
}

void PostgresStore::mark_job_running(std::int64_t id) {
  pool_.transact([&](pqxx::work& w) {
    w.exec_params(
        "UPDATE jobs SET state = 'running', progress = 0, updated_at = now() WHERE id = $1 AND "
        "state = 'pending'",
        id);
  });
}

void PostgresStore::set_job_progress(std::int64_t id, double progress) {
  pool_.transact([&](pqxx::work& w) {
    w.exec_params(
        "UPDATE jobs SET progress = $1, updated_at = now() WHERE id = $2 AND state = 'running'",
        progress, id);
  });
}

void PostgresStore::fail_job(std::int64_t id, const std::string& message) {
  pool_.transact([&](pqxx::work& w) {
    w.exec_params(
        "UPDATE jobs SET state = 'failed', error = $1, upload = NULL, geometry = NULL, "
        "lease_owner = NULL, updated_at = now() WHERE id = $2 AND state <> 'done'",
        message, id);
  });
}

void PostgresStore::mark_job_done(std::int64_t id) {
  pool_.transact([&](pqxx::work& w) {
    w.exec_params(
        "UPDATE jobs SET state = 'done', progress = 1, upload = NULL, geometry = NULL, "
        "lease_owner = NULL, updated_at = now() WHERE id = $1",
        id);
  });
}

void PostgresStore::complete_job(std::int64_t job_id, const ModelRecord& m,
                                 std::span<const std::byte> file, const ModelAnalysis& analysis,
                                 const std::string& signature_key,
                                 std::span<const std::byte> geometry) {
  bool wrote = false;
  pool_.transact([&](pqxx::work& w) {
    const auto state = w.exec_params("SELECT state FROM jobs WHERE id = $1 FOR UPDATE", job_id);
    if (!state.empty() && state[0][0].as<std::string>() == "done") return;
    if (w.exec_params("SELECT 1 FROM models WHERE id = $1", m.id).empty()) {
      write_model(w, m, file, analysis, signature_key, geometry);
      wrote = true;
    }
    w.exec_params(
        "UPDATE jobs SET state = 'done', progress = 1, error = NULL, upload = NULL, "
        "geometry = NULL, lease_owner = NULL, updated_at = now() WHERE id = $1",
        job_id);
  });
  if (wrote) note_geometry(m.id, !geometry.empty());
}

void PostgresStore::insert_models(std::span<const NewModel> models,
                                  const std::string& signature_key) {
  pool_.transact([&](pqxx::work& w) {
    for (const NewModel& model : models) {
      write_model(w, model.record, model.file, *model.analysis, signature_key, {});
    }
  });
  for (const NewModel& model : models) note_geometry(model.record.id, false);
}

void PostgresStore::write_model(pqxx::work& w, const ModelRecord& m,
                                std::span<const std::byte> file, const ModelAnalysis& analysis,
                                const std::string& signature_key,
                                std::span<const std::byte> geometry) {
  w.exec_params(std::string("INSERT INTO models (") + kModelColumns +
                    ") VALUES ($1, $2, $3, $4, to_char(now() AT TIME ZONE 'UTC', "
                    "'YYYY-MM-DD\"T\"HH24:MI:SS\"Z\"'), $5, $6, $7, $8, $9, $10, $11, $12, $13, "
                    "$14, $15, $16, $17, $18, $19, $20, $21)",
                m.id, m.name, m.content_hash, m.format, m.file_size, m.triangles, m.vertices,
                m.area, m.input_triangles, m.degenerate_dropped, m.center.x, m.center.y, m.center.z,
                m.radius, m.viewpoints, m.width, m.height, m.totals.H_O, m.totals.H_O_given_V,
                m.totals.I_VO, m.up_axis);
  w.exec_params("INSERT INTO model_files (model_id, bytes) VALUES ($1, $2)", m.id, bytea(file));
  w.exec_params("INSERT INTO descriptors (model_id, record) VALUES ($1, $2)", m.id,
                bytea(encode_descriptor(analysis.descriptor)));
  w.exec_params("INSERT INTO signatures (model_id, signature, signature_key) VALUES ($1, $2, $3)",
                m.id, bytea(encode_signature(analysis.signature)), signature_key);
  for (std::size_t rank = 0; rank < analysis.best_views.size(); ++rank) {
    const BestView& view = analysis.best_views[rank];
    w.exec_params(
        "INSERT INTO best_views (model_id, rank, viewpoint_id, x, y, z, vmi_merged, ratio) "
        "VALUES ($1, $2, $3, $4, $5, $6, $7, $8)",
        m.id, static_cast<std::int64_t>(rank), static_cast<std::int64_t>(view.viewpoint),
        view.position.x, view.position.y, view.position.z, view.vmi_merged, view.ratio);
  }
  if (!geometry.empty()) {
    w.exec_params("INSERT INTO model_geometry (model_id, ply) VALUES ($1, $2)", m.id,
                  bytea(geometry));
  }
  w.exec_params("INSERT INTO thumbnails (model_id, png) VALUES ($1, $2)", m.id,
                bytea(analysis.thumbnail_png));
  const auto vertex = [&](const char* kind, const std::vector<double>& vals) {
    w.exec_params("INSERT INTO vertex_values (model_id, kind, vals) VALUES ($1, $2, $3)", m.id,
                  kind, bytea(doubles_to_blob(vals)));
  };
  vertex("saliency", analysis.vertex_saliency);
  vertex("ao", analysis.vertex_ao);
  if (!analysis.vertex_pmi.empty()) vertex("pmi", analysis.vertex_pmi);
  w.exec_params("INSERT INTO viewpoint_values (model_id, kind, vals) VALUES ($1, $2, $3)", m.id,
                "unstability", bytea(doubles_to_blob(unstability_values(analysis.descriptor))));
  const std::pair<const char*, const std::vector<std::uint32_t>*> tours[] = {
      {"guided", &analysis.guided_tour}, {"exploratory", &analysis.exploratory_tour}};
  for (const auto& [kind, path] : tours) {
    if (path->empty()) continue;
    // One statement per tour: its steps as arrays.
    std::string steps = "{";
    std::string ids = "{";
    for (std::size_t step = 0; step < path->size(); ++step) {
      if (step > 0) {
        steps += ',';
        ids += ',';
      }
      steps += std::to_string(step);
      ids += std::to_string((*path)[step]);
    }
    w.exec_params(
        "INSERT INTO tours (model_id, kind, step, viewpoint_id) SELECT $1, $2, s, v FROM "
        "unnest($3::int[], $4::int[]) AS t(s, v)",
        m.id, kind, steps + "}", ids + "}");
  }
}

void PostgresStore::complete_reanalysis(std::int64_t job_id, const std::string& model_id,
                                        const ModelAnalysis& analysis,
                                        const std::string& signature_key) {
  pool_.transact([&](pqxx::work& w) {
    w.exec_params(
        "INSERT INTO descriptors (model_id, record) VALUES ($1, $2) ON CONFLICT (model_id) DO "
        "UPDATE SET record = EXCLUDED.record",
        model_id, bytea(encode_descriptor(analysis.descriptor)));
    w.exec_params(
        "INSERT INTO signatures (model_id, signature, signature_key) VALUES ($1, $2, $3) ON "
        "CONFLICT (model_id) DO UPDATE SET signature = EXCLUDED.signature, signature_key = "
        "EXCLUDED.signature_key",
        model_id, bytea(encode_signature(analysis.signature)), signature_key);
    w.exec_params(
        "INSERT INTO viewpoint_values (model_id, kind, vals) VALUES ($1, 'unstability', $2) ON "
        "CONFLICT DO NOTHING",
        model_id, bytea(doubles_to_blob(unstability_values(analysis.descriptor))));
    w.exec_params(
        "UPDATE jobs SET state = 'done', progress = 1, error = NULL, lease_owner = NULL, "
        "updated_at = now() WHERE id = $1",
        job_id);
  });
}

std::map<std::string, std::int64_t> PostgresStore::job_counts() {
  std::map<std::string, std::int64_t> counts{
      {"pending", 0}, {"running", 0}, {"done", 0}, {"failed", 0}};
  pool_.transact([&](pqxx::work& w) {
    for (const auto& r : w.exec("SELECT state, count(*) FROM jobs GROUP BY state")) {
      counts[r[0].as<std::string>()] = r[1].as<std::int64_t>();
    }
  });
  return counts;
}

std::optional<JobRecord> PostgresStore::claim_job(const std::string& worker,
                                                  std::chrono::seconds lease, int max_attempts) {
  std::optional<JobRecord> job;
  pool_.transact([&](pqxx::work& w) {
    w.exec_params(
        "UPDATE jobs SET state = 'failed', upload = NULL, geometry = NULL, lease_owner = NULL, "
        "updated_at = now(), error = 'abandoned: ' || attempts || ' workers stopped answering "
        "while ingesting it (the input may crash or exhaust a worker)' "
        "WHERE state = 'running' AND lease_until < now() AND attempts >= $1",
        max_attempts);
    const auto r = w.exec_params(
        std::string("UPDATE jobs SET state = 'running', progress = 0, lease_owner = $1, "
                    "lease_until = now() + make_interval(secs => $2), attempts = attempts + 1, "
                    "updated_at = now() WHERE id = (SELECT id FROM jobs WHERE state = 'pending' "
                    "OR (state = 'running' AND lease_until < now()) ORDER BY id "
                    "FOR UPDATE SKIP LOCKED LIMIT 1) RETURNING ") +
            kJobColumns,
        worker, static_cast<double>(lease.count()));
    if (!r.empty()) job = read_job(r[0]);
  });
  return job;
}

bool PostgresStore::renew_lease(std::int64_t job, const std::string& worker,
                                std::chrono::seconds lease) {
  bool held = false;
  pool_.transact([&](pqxx::work& w) {
    held = w.exec_params(
                "UPDATE jobs SET lease_until = now() + make_interval(secs => $1) WHERE id = $2 "
                "AND lease_owner = $3 AND state = 'running'",
                static_cast<double>(lease.count()), job, worker)
               .affected_rows() > 0;
  });
  return held;
}

void PostgresStore::release_job(std::int64_t job, const std::string& worker) {
  pool_.transact([&](pqxx::work& w) {
    w.exec_params(
        "UPDATE jobs SET state = 'pending', progress = 0, lease_owner = NULL, lease_until = NULL, "
        "attempts = greatest(attempts - 1, 0) WHERE id = $1 AND lease_owner = $2 AND "
        "state = 'running'",
        job, worker);
  });
}

std::int64_t PostgresStore::last_change() {
  std::int64_t seq = 0;
  pool_.transact([&](pqxx::work& w) {
    seq = w.exec1("SELECT coalesce(max(seq), 0) FROM model_changes")[0].as<std::int64_t>();
  });
  return seq;
}

std::vector<ModelChange> PostgresStore::changes_since(std::int64_t seq, std::size_t limit) {
  std::vector<ModelChange> changes;
  pool_.transact([&](pqxx::work& w) {
    for (const auto& r : w.exec_params(
             "SELECT c.seq, c.model_id, m.name, s.signature, s.signature_key FROM model_changes c "
             "LEFT JOIN models m ON m.id = c.model_id LEFT JOIN signatures s ON s.model_id = "
             "c.model_id WHERE c.seq > $1 ORDER BY c.seq LIMIT $2",
             seq, static_cast<std::int64_t>(limit))) {
      ModelChange change;
      change.seq = r[0].as<std::int64_t>();
      change.id = r[1].as<std::string>();
      if (!r[2].is_null() && !r[3].is_null()) {
        change.row = SignatureRow{change.id, r[2].as<std::string>(), read_unsigned(r[3]),
                                  r[4].as<std::string>()};
      }
      changes.push_back(std::move(change));
    }
  });
  return changes;
}

}  // namespace vp::server
