#include "store/sqlite_store.h"

#include <filesystem>
#include <limits>

#include "common/error.h"
#include "store/database.h"
#include "store/migrations.h"

namespace vp::server {
namespace {

constexpr const char* kModelColumns =
    "id, name, content_hash, format, created_at, file_size, triangles, vertices, area, "
    "input_triangles, degenerate_dropped, center_x, center_y, center_z, radius, viewpoints, width, "
    "height, h_o, h_o_given_v, i_vo, up_axis";

ModelRecord read_model(const Statement& s) {
  ModelRecord m;
  m.id = s.column_text(0);
  m.name = s.column_text(1);
  m.content_hash = s.column_text(2);
  m.format = s.column_text(3);
  m.created_at = s.column_text(4);
  m.file_size = s.column_int(5);
  m.triangles = s.column_int(6);
  m.vertices = s.column_int(7);
  m.area = s.column_double(8);
  m.input_triangles = s.column_int(9);
  m.degenerate_dropped = s.column_int(10);
  m.center = {s.column_double(11), s.column_double(12), s.column_double(13)};
  m.radius = s.column_double(14);
  m.viewpoints = static_cast<int>(s.column_int(15));
  m.width = static_cast<int>(s.column_int(16));
  m.height = static_cast<int>(s.column_int(17));
  m.totals = {s.column_double(18), s.column_double(19), s.column_double(20)};
  m.up_axis = s.column_text(21);
  return m;
}

constexpr const char* kJobColumns =
    "id, model_id, name, content_hash, format_hint, state, progress, error, kind, up_axis";

JobRecord read_job(const Statement& s) {
  JobRecord j;
  j.id = s.column_int(0);
  j.model_id = s.column_text(1);
  j.name = s.column_text(2);
  j.content_hash = s.column_text(3);
  j.format_hint = s.column_text(4);
  j.state = parse_job_state(s.column_text(5));
  j.progress = s.column_double(6);
  if (!s.column_is_null(7)) j.error = s.column_text(7);
  j.kind = parse_job_kind(s.column_text(8));
  if (!s.column_is_null(9)) j.up_axis = s.column_text(9);
  return j;
}

// The first job a query over one key finds (its WHERE, ORDER BY and LIMIT after the columns).
template <class Key>
std::optional<JobRecord> first_job(Database& db, std::string_view condition, const Key& key) {
  auto s =
      db.prepare(std::string("SELECT ") + kJobColumns + " FROM jobs " + std::string(condition));
  s.bind(1, key);
  if (!s.step()) return std::nullopt;
  return read_job(s);
}

std::vector<std::byte> to_blob(const std::vector<std::uint8_t>& bytes) {
  const auto b = std::as_bytes(std::span(bytes));
  return {b.begin(), b.end()};
}

std::span<const std::uint8_t> as_unsigned(const std::vector<std::byte>& blob) {
  return {reinterpret_cast<const std::uint8_t*>(blob.data()), blob.size()};
}

// The per-viewpoint unstability the web client draws, from the descriptor's sphere.
std::vector<double> unstability_values(const Descriptor& d) {
  const auto values = d.sphere(SphereKind::unstability);
  return {values.begin(), values.end()};
}

std::span<const std::byte> as_bytes(const std::vector<std::uint8_t>& v) {
  return std::as_bytes(std::span(v));
}

}  // namespace

SqliteStore::SqliteStore(const std::string& path, std::uintmax_t whole_check_bytes)
    : owner_(path), db_(path), reserve_(path) {
  // Read-only checks first: a foreign or damaged file is refused exactly as it was found.
  try {
    require_viewpoint_database(db_);
  } catch (const Error&) {
    owner_.remove_created_lock_file();
    throw;
  }
  std::error_code unknown;
  const std::uintmax_t bytes = path == ":memory:" ? 0 : std::filesystem::file_size(path, unknown);
  if (unknown || bytes <= whole_check_bytes) {
    require_intact_database(db_);
  } else {
    // The jobs the start resumes; the models and signatures it reads fail it if damaged.
    require_intact_database(db_, "jobs");
    background_check_ = std::make_unique<BackgroundCheck>(path);
  }
  db_.use_write_ahead_log();
  db_.checkpoint_and_truncate();  // a WAL a previous run left behind
  apply_migrations(db_);          // 004 records the application_id
  reserve_.restore();
  if (path != ":memory:") probe_ = std::make_unique<Database>(path);
  auto s =
      db_.prepare("SELECT id FROM models WHERE id NOT IN (SELECT model_id FROM model_geometry)");
  while (s.step()) missing_geometry_.insert(s.column_text(0));
}

void SqliteStore::note_geometry(const std::string& id, bool stored) {
  std::lock_guard lock(missing_geometry_mutex_);
  if (stored) {
    missing_geometry_.erase(id);
  } else {
    missing_geometry_.insert(id);
  }
}

bool SqliteStore::geometry_stored(const std::string& id) const {
  std::lock_guard lock(missing_geometry_mutex_);
  return !missing_geometry_.contains(id);
}

void SqliteStore::after_write(std::size_t bytes) {
  // Without this the WAL keeps the size of the largest transaction (hundreds of MiB after a
  // big upload) until the process ends. A reader still holding the WAL lets the next one finish.
  if (bytes >= kLargeWrite) db_.checkpoint_and_truncate();
}

void SqliteStore::start_background_checks() {
  if (background_check_) background_check_->start();
}

bool SqliteStore::background_checks_pending() const {
  return background_check_ && !background_check_->finished();
}

std::size_t SqliteStore::check_health() {
  if (const auto problems = background_check_ ? background_check_->problems() : std::nullopt) {
    throw Error(ErrorCode::unavailable,
                "store damaged: PRAGMA quick_check (run since start) found: " + *problems);
  }
  const StoreErrorCounts errors = error_counts();
  if (errors.corrupt > 0 || errors.io > 0) {
    throw Error(ErrorCode::unavailable,
                "store failing since " + std::to_string(errors.corrupt + errors.io) +
                    " error(s) (corrupt " + std::to_string(errors.corrupt) + ", I/O " +
                    std::to_string(errors.io) + "), the last: " + errors.last_damage);
  }
  try {
    std::unique_lock lock = probe_ ? std::unique_lock(probe_mutex_) : std::unique_lock(mutex_);
    auto s = (probe_ ? *probe_ : db_).prepare("SELECT count(*) FROM models");
    s.step();
    return static_cast<std::size_t>(s.column_int(0));
  } catch (const Error& e) {
    throw Error(ErrorCode::unavailable, std::string("store failing: ") + e.what());
  }
}

StoreErrorCounts SqliteStore::error_counts() const {
  StoreErrorCounts counts = db_.error_counts();
  if (probe_) counts += probe_->error_counts();
  return counts;
}

SqliteStore::~SqliteStore() = default;

std::optional<ModelRecord> SqliteStore::find_model(const std::string& id) {
  std::lock_guard lock(mutex_);
  auto s = db_.prepare(std::string("SELECT ") + kModelColumns + " FROM models WHERE id = ?");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return read_model(s);
}

std::vector<ModelRecord> SqliteStore::list_models(const ModelListing& listing) {
  // Only the conditions asked for: SQLite plans a range on the index from a plain comparison, not
  // from one inside an OR.
  std::string sql = std::string("SELECT ") + kModelColumns + " FROM models WHERE 1";
  if (listing.after) sql += " AND (created_at, id) > (?1, ?2)";
  if (!listing.name.empty()) sql += " AND instr(lower(name), lower(?3)) > 0";
  sql += " ORDER BY created_at, id LIMIT ?4";
  std::lock_guard lock(mutex_);
  auto s = db_.prepare(sql);
  if (listing.after) s.bind(1, listing.after->created_at).bind(2, listing.after->id);
  if (!listing.name.empty()) s.bind(3, listing.name);
  s.bind(4, listing.limit > static_cast<std::size_t>(std::numeric_limits<std::int64_t>::max())
                ? std::int64_t{-1}  // no limit
                : static_cast<std::int64_t>(listing.limit));
  std::vector<ModelRecord> models;
  while (s.step()) models.push_back(read_model(s));
  return models;
}

std::size_t SqliteStore::model_count() {
  std::lock_guard lock(mutex_);
  auto s = db_.prepare("SELECT count(*) FROM models");
  s.step();
  return static_cast<std::size_t>(s.column_int(0));
}

bool SqliteStore::delete_model(const std::string& id) {
  std::lock_guard lock(mutex_);
  const auto delete_rows = [&] {
    Transaction transaction(db_);
    auto s = db_.prepare("DELETE FROM models WHERE id = ?");
    s.bind(1, id).run();
    const bool deleted = db_.changes() > 0;
    transaction.commit();
    return deleted;
  };
  const std::uint64_t full_before = db_.error_counts().full;
  bool deleted = false;
  try {
    deleted = delete_rows();
  } catch (const Error&) {
    // The disk is full: the reserve makes room for the deletion's few pages in the WAL.
    if (db_.error_counts().full == full_before || !reserve_.release()) throw;
    deleted = delete_rows();
  }
  // A deletion only frees pages, which later models reuse; checkpointing at once hands the WAL's
  // space back to the disk.
  if (deleted) note_geometry(id, true);
  if (deleted && db_.checkpoint_and_truncate()) reserve_.restore();
  return deleted;
}

std::optional<StoredDescriptor> SqliteStore::descriptor(const std::string& id) {
  std::lock_guard lock(mutex_);
  auto s = db_.prepare(
      "SELECT d.record, s.signature, s.signature_key FROM descriptors d "
      "JOIN signatures s ON s.model_id = d.model_id WHERE d.model_id = ?");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return StoredDescriptor{decode_descriptor(as_unsigned(s.column_blob(0))),
                          decode_signature(as_unsigned(s.column_blob(1))), s.column_text(2)};
}

std::optional<Descriptor> SqliteStore::descriptor_record(const std::string& id) {
  std::lock_guard lock(mutex_);
  auto s = db_.prepare("SELECT record FROM descriptors WHERE model_id = ?");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return decode_descriptor(as_unsigned(s.column_blob(0)));
}

void SqliteStore::visit_signatures(std::size_t batch,
                                   const std::function<void(std::vector<SignatureRow>&)>& visit) {
  std::lock_guard lock(mutex_);
  // Storage (rowid) order reads the table front to back; each name is one primary-key lookup.
  auto s = db_.prepare(
      "SELECT s.model_id, m.name, s.signature, s.signature_key FROM signatures s "
      "JOIN models m ON m.id = s.model_id ORDER BY s.rowid");
  std::vector<SignatureRow> rows;
  while (s.step()) {
    const std::vector<std::byte> blob = s.column_blob(2);
    const auto bytes = as_unsigned(blob);
    rows.push_back(
        {s.column_text(0), s.column_text(1), {bytes.begin(), bytes.end()}, s.column_text(3)});
    if (rows.size() >= batch) {
      visit(rows);
      rows.clear();
    }
  }
  if (!rows.empty()) visit(rows);
}

void SqliteStore::replace_signature(const std::string& id, const HarmonicSignature& signature,
                                    const std::string& key) {
  std::lock_guard lock(mutex_);
  db_.prepare("UPDATE signatures SET signature = ?, signature_key = ? WHERE model_id = ?")
      .bind_blob(1, to_blob(encode_signature(signature)))
      .bind(2, key)
      .bind(3, id)
      .run();
}

std::vector<ModelRecord> SqliteStore::models_without_descriptor() {
  std::lock_guard lock(mutex_);
  auto s = db_.prepare(std::string("SELECT ") + kModelColumns +
                       " FROM models WHERE id NOT IN (SELECT model_id FROM descriptors) "
                       "ORDER BY created_at, id");
  std::vector<ModelRecord> models;
  while (s.step()) models.push_back(read_model(s));
  return models;
}

std::vector<BestView> SqliteStore::best_views(const std::string& id) {
  std::lock_guard lock(mutex_);
  auto s = db_.prepare(
      "SELECT viewpoint_id, x, y, z, vmi_merged, ratio FROM best_views WHERE model_id = ? "
      "ORDER BY rank");
  s.bind(1, id);
  std::vector<BestView> views;
  while (s.step()) {
    views.push_back({static_cast<std::uint32_t>(s.column_int(0)),
                     {s.column_double(1), s.column_double(2), s.column_double(3)},
                     s.column_double(4),
                     s.column_double(5)});
  }
  return views;
}

std::optional<std::vector<std::byte>> SqliteStore::thumbnail(const std::string& id) {
  std::lock_guard lock(mutex_);
  auto s = db_.prepare("SELECT png FROM thumbnails WHERE model_id = ?");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return s.column_blob(0);
}

std::optional<std::vector<std::byte>> SqliteStore::original_file(const std::string& id) {
  std::lock_guard lock(mutex_);
  auto s = db_.prepare("SELECT bytes FROM model_files WHERE model_id = ?");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return s.column_blob(0);
}

std::optional<std::vector<double>> SqliteStore::vertex_values(const std::string& id,
                                                              const std::string& kind) {
  std::lock_guard lock(mutex_);
  auto s = db_.prepare("SELECT vals FROM vertex_values WHERE model_id = ? AND kind = ?");
  s.bind(1, id).bind(2, kind);
  if (!s.step()) return std::nullopt;
  return blob_to_doubles(s.column_blob(0));
}

std::optional<std::vector<double>> SqliteStore::viewpoint_values(const std::string& id,
                                                                 const std::string& kind) {
  std::lock_guard lock(mutex_);
  auto s = db_.prepare("SELECT vals FROM viewpoint_values WHERE model_id = ? AND kind = ?");
  s.bind(1, id).bind(2, kind);
  if (!s.step()) return std::nullopt;
  return blob_to_doubles(s.column_blob(0));
}

std::optional<std::vector<std::uint32_t>> SqliteStore::tour(const std::string& id,
                                                            const std::string& kind) {
  std::lock_guard lock(mutex_);
  auto s =
      db_.prepare("SELECT viewpoint_id FROM tours WHERE model_id = ? AND kind = ? ORDER BY step");
  s.bind(1, id).bind(2, kind);
  std::vector<std::uint32_t> path;
  while (s.step()) path.push_back(static_cast<std::uint32_t>(s.column_int(0)));
  if (path.empty()) return std::nullopt;
  return path;
}

bool SqliteStore::set_up_axis(const std::string& id, const std::string& up_axis) {
  std::lock_guard lock(mutex_);
  db_.prepare("UPDATE models SET up_axis = ? WHERE id = ?").bind(1, up_axis).bind(2, id).run();
  return db_.changes() > 0;
}

bool SqliteStore::rename_model(const std::string& id, const std::string& name) {
  std::lock_guard lock(mutex_);
  db_.prepare("UPDATE models SET name = ? WHERE id = ?").bind(1, name).bind(2, id).run();
  return db_.changes() > 0;
}

bool SqliteStore::replace_thumbnail(const std::string& id, std::span<const std::uint8_t> png,
                                    const std::string& drawn_with) {
  std::lock_guard lock(mutex_);
  db_.prepare(
         "UPDATE thumbnails SET png = ? WHERE model_id = ? AND "
         "(SELECT up_axis FROM models WHERE id = ?) = ?")
      .bind_blob(1, std::as_bytes(png))
      .bind(2, id)
      .bind(3, id)
      .bind(4, drawn_with)
      .run();
  return db_.changes() > 0;
}

std::optional<std::vector<std::byte>> SqliteStore::geometry(
    const std::string& id, const std::function<std::vector<std::byte>()>& compute) {
  const auto stored = [&]() -> std::optional<std::vector<std::byte>> {
    std::lock_guard lock(mutex_);
    auto s = db_.prepare("SELECT ply FROM model_geometry WHERE model_id = ?");
    s.bind(1, id);
    if (!s.step()) return std::nullopt;
    return s.column_blob(0);
  };
  if (auto ply = stored()) return ply;
  // Stored before geometry was kept: computed once (the others wait here, then read it).
  std::lock_guard once(geometry_mutex_);
  if (auto ply = stored()) return ply;
  std::vector<std::byte> ply = compute();
  std::lock_guard lock(mutex_);
  auto s = db_.prepare(
      "INSERT INTO model_geometry (model_id, ply) SELECT ?, ? "
      "WHERE EXISTS (SELECT 1 FROM models WHERE id = ?)");
  s.bind(1, id).bind_blob(2, ply).bind(3, id).run();
  if (db_.changes() == 0) return std::nullopt;  // deleted meanwhile
  note_geometry(id, true);
  after_write(ply.size());
  return ply;
}

JobRecord SqliteStore::create_job(const std::string& model_id, const std::string& name,
                                  const std::string& content_hash, const std::string& format_hint,
                                  std::span<const std::byte> upload, const std::string& up_axis,
                                  std::span<const std::byte> geometry) {
  std::lock_guard lock(mutex_);
  auto s = db_.prepare(
      "INSERT INTO jobs (model_id, name, content_hash, format_hint, state, upload, up_axis, "
      "geometry) VALUES (?, ?, ?, ?, 'pending', ?, ?, ?)");
  s.bind(1, model_id).bind(2, name).bind(3, content_hash).bind(4, format_hint).bind_blob(5, upload);
  if (up_axis.empty()) {
    s.bind_null(6);
  } else {
    s.bind(6, up_axis);
  }
  if (geometry.empty()) {
    s.bind_null(7);
  } else {
    s.bind_blob(7, geometry);
  }
  s.run();
  JobRecord job;
  job.id = db_.last_insert_rowid();
  job.model_id = model_id;
  job.name = name;
  job.content_hash = content_hash;
  job.format_hint = format_hint;
  if (!up_axis.empty()) job.up_axis = up_axis;
  after_write(upload.size() + geometry.size());
  return job;
}

JobRecord SqliteStore::thumbnail_job(const ModelRecord& model) {
  std::lock_guard lock(mutex_);
  Transaction transaction(db_);
  auto pending = db_.prepare(std::string("SELECT ") + kJobColumns +
                             " FROM jobs WHERE model_id = ? AND kind = 'thumbnail' AND "
                             "state = 'pending' ORDER BY id LIMIT 1");
  pending.bind(1, model.id);
  if (pending.step()) return read_job(pending);
  db_.prepare(
         "INSERT INTO jobs (model_id, name, content_hash, format_hint, state, kind) "
         "VALUES (?, ?, ?, ?, 'pending', 'thumbnail')")
      .bind(1, model.id)
      .bind(2, model.name)
      .bind(3, model.content_hash)
      .bind(4, model.format)
      .run();
  JobRecord job;
  job.id = db_.last_insert_rowid();
  job.model_id = model.id;
  job.name = model.name;
  job.content_hash = model.content_hash;
  job.format_hint = model.format;
  job.kind = JobKind::thumbnail;
  transaction.commit();
  return job;
}

JobRecord SqliteStore::create_reanalysis_job(const ModelRecord& model) {
  std::lock_guard lock(mutex_);
  auto s = db_.prepare(
      "INSERT INTO jobs (model_id, name, content_hash, format_hint, state, kind) "
      "VALUES (?, ?, ?, ?, 'pending', 'reanalyze')");
  s.bind(1, model.id).bind(2, model.name).bind(3, model.content_hash).bind(4, model.format).run();
  JobRecord job;
  job.id = db_.last_insert_rowid();
  job.model_id = model.id;
  job.name = model.name;
  job.content_hash = model.content_hash;
  job.format_hint = model.format;
  job.kind = JobKind::reanalyze;
  return job;
}

std::vector<JobRecord> SqliteStore::recent_jobs(std::size_t limit) {
  std::lock_guard lock(mutex_);
  auto s =
      db_.prepare(std::string("SELECT ") + kJobColumns + " FROM jobs ORDER BY id DESC LIMIT ?");
  s.bind(1, static_cast<std::int64_t>(limit));
  std::vector<JobRecord> jobs;
  while (s.step()) jobs.push_back(read_job(s));
  return jobs;
}

std::optional<JobRecord> SqliteStore::active_reanalysis(const std::string& model_id) {
  std::lock_guard lock(mutex_);
  return first_job(db_,
                   "WHERE model_id = ? AND kind = 'reanalyze' AND state IN ('pending', 'running') "
                   "ORDER BY id LIMIT 1",
                   model_id);
}

std::optional<JobRecord> SqliteStore::find_job(std::int64_t id) {
  std::lock_guard lock(mutex_);
  return first_job(db_, "WHERE id = ?", id);
}

std::optional<JobRecord> SqliteStore::active_job_for_hash(const std::string& hash) {
  std::lock_guard lock(mutex_);
  return first_job(db_,
                   "WHERE content_hash = ? AND kind = 'ingest' AND state IN ('pending', 'running') "
                   "ORDER BY id LIMIT 1",
                   hash);
}

std::optional<JobRecord> SqliteStore::last_done_job_for_model(const std::string& model_id) {
  std::lock_guard lock(mutex_);
  return first_job(
      db_, "WHERE model_id = ? AND kind = 'ingest' AND state = 'done' ORDER BY id DESC LIMIT 1",
      model_id);
}

std::vector<std::int64_t> SqliteStore::requeue_unfinished_jobs() {
  std::lock_guard lock(mutex_);
  Transaction transaction(db_);
  db_.execute("UPDATE jobs SET state = 'pending', progress = 0 WHERE state = 'running'");
  auto s = db_.prepare("SELECT id FROM jobs WHERE state = 'pending' ORDER BY id");
  std::vector<std::int64_t> ids;
  while (s.step()) ids.push_back(s.column_int(0));
  transaction.commit();
  return ids;
}

std::optional<std::vector<std::byte>> SqliteStore::job_upload(std::int64_t id) {
  std::lock_guard lock(mutex_);
  auto s = db_.prepare("SELECT upload FROM jobs WHERE id = ? AND upload IS NOT NULL");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return s.column_blob(0);
}

std::optional<std::vector<std::byte>> SqliteStore::job_geometry(std::int64_t id) {
  std::lock_guard lock(mutex_);
  auto s = db_.prepare("SELECT geometry FROM jobs WHERE id = ? AND geometry IS NOT NULL");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return s.column_blob(0);
}

void SqliteStore::mark_job_running(std::int64_t id) {
  std::lock_guard lock(mutex_);
  auto s = db_.prepare(
      "UPDATE jobs SET state = 'running', progress = 0, "
      "updated_at = strftime('%Y-%m-%dT%H:%M:%SZ', 'now') WHERE id = ?");
  s.bind(1, id).run();
}

void SqliteStore::set_job_progress(std::int64_t id, double progress) {
  std::lock_guard lock(mutex_);
  auto s = db_.prepare(
      "UPDATE jobs SET progress = ?, updated_at = strftime('%Y-%m-%dT%H:%M:%SZ', 'now') "
      "WHERE id = ? AND state = 'running'");
  s.bind(1, progress).bind(2, id).run();
}

void SqliteStore::fail_job(std::int64_t id, const std::string& message) {
  std::lock_guard lock(mutex_);
  auto s = db_.prepare(
      "UPDATE jobs SET state = 'failed', error = ?, upload = NULL, geometry = NULL, "
      "updated_at = strftime('%Y-%m-%dT%H:%M:%SZ', 'now') WHERE id = ?");
  s.bind(1, message).bind(2, id).run();
}

void SqliteStore::mark_job_done(std::int64_t id) {
  std::lock_guard lock(mutex_);
  auto s = db_.prepare(
      "UPDATE jobs SET state = 'done', progress = 1, upload = NULL, geometry = NULL, "
      "updated_at = strftime('%Y-%m-%dT%H:%M:%SZ', 'now') WHERE id = ?");
  s.bind(1, id).run();
}

void SqliteStore::complete_job(std::int64_t job_id, const ModelRecord& m,
                               std::span<const std::byte> file, const ModelAnalysis& analysis,
                               const std::string& signature_key,
                               std::span<const std::byte> geometry) {
  std::lock_guard lock(mutex_);
  Transaction transaction(db_);
  write_model_locked(m, file, analysis, signature_key, geometry);
  db_.prepare(
         "UPDATE jobs SET state = 'done', progress = 1, error = NULL, upload = NULL, "
         "geometry = NULL, updated_at = strftime('%Y-%m-%dT%H:%M:%SZ', 'now') WHERE id = ?")
      .bind(1, job_id)
      .run();
  transaction.commit();
  note_geometry(m.id, !geometry.empty());
  after_write(file.size() + geometry.size());
}

void SqliteStore::insert_models(std::span<const NewModel> models,
                                const std::string& signature_key) {
  std::lock_guard lock(mutex_);
  Transaction transaction(db_);
  std::size_t bytes = 0;
  for (const NewModel& model : models) {
    write_model_locked(model.record, model.file, *model.analysis, signature_key, {});
    bytes += model.file.size();
  }
  transaction.commit();
  for (const NewModel& model : models) note_geometry(model.record.id, false);
  after_write(bytes);
}

void SqliteStore::write_model_locked(const ModelRecord& m, std::span<const std::byte> file,
                                     const ModelAnalysis& analysis,
                                     const std::string& signature_key,
                                     std::span<const std::byte> geometry) {
  {
    auto s = db_.prepare(std::string("INSERT INTO models (") + kModelColumns +
                         ") VALUES (?, ?, ?, ?, strftime('%Y-%m-%dT%H:%M:%SZ', 'now'), ?, ?, ?, ?, "
                         "?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    s.bind(1, m.id).bind(2, m.name).bind(3, m.content_hash).bind(4, m.format);
    s.bind(5, m.file_size).bind(6, m.triangles).bind(7, m.vertices).bind(8, m.area);
    s.bind(9, m.input_triangles).bind(10, m.degenerate_dropped);
    s.bind(11, m.center.x).bind(12, m.center.y).bind(13, m.center.z).bind(14, m.radius);
    s.bind(15, std::int64_t{m.viewpoints}).bind(16, std::int64_t{m.width});
    s.bind(17, std::int64_t{m.height});
    s.bind(18, m.totals.H_O).bind(19, m.totals.H_O_given_V).bind(20, m.totals.I_VO);
    s.bind(21, m.up_axis);
    s.run();
  }
  db_.prepare("INSERT INTO model_files (model_id, bytes) VALUES (?, ?)")
      .bind(1, m.id)
      .bind_blob(2, file)
      .run();
  db_.prepare("INSERT INTO descriptors (model_id, record) VALUES (?, ?)")
      .bind(1, m.id)
      .bind_blob(2, to_blob(encode_descriptor(analysis.descriptor)))
      .run();
  db_.prepare("INSERT INTO signatures (model_id, signature, signature_key) VALUES (?, ?, ?)")
      .bind(1, m.id)
      .bind_blob(2, to_blob(encode_signature(analysis.signature)))
      .bind(3, signature_key)
      .run();
  {
    auto s = db_.prepare(
        "INSERT INTO best_views (model_id, rank, viewpoint_id, x, y, z, vmi_merged, ratio) "
        "VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
    for (std::size_t rank = 0; rank < analysis.best_views.size(); ++rank) {
      const BestView& view = analysis.best_views[rank];
      s.reset();
      s.bind(1, m.id).bind(2, static_cast<std::int64_t>(rank));
      s.bind(3, static_cast<std::int64_t>(view.viewpoint));
      s.bind(4, view.position.x).bind(5, view.position.y).bind(6, view.position.z);
      s.bind(7, view.vmi_merged).bind(8, view.ratio);
      s.run();
    }
  }
  if (!geometry.empty()) {
    db_.prepare("INSERT INTO model_geometry (model_id, ply) VALUES (?, ?)")
        .bind(1, m.id)
        .bind_blob(2, geometry)
        .run();
  }
  db_.prepare("INSERT INTO thumbnails (model_id, png) VALUES (?, ?)")
      .bind(1, m.id)
      .bind_blob(2, as_bytes(analysis.thumbnail_png))
      .run();
  {
    auto s = db_.prepare("INSERT INTO vertex_values (model_id, kind, vals) VALUES (?, ?, ?)");
    s.bind(1, m.id).bind(2, std::string_view("saliency"));
    s.bind_blob(3, doubles_to_blob(analysis.vertex_saliency)).run();
    s.reset();
    s.bind(1, m.id).bind(2, std::string_view("ao"));
    s.bind_blob(3, doubles_to_blob(analysis.vertex_ao)).run();
    if (!analysis.vertex_pmi.empty()) {
      s.reset();
      s.bind(1, m.id).bind(2, std::string_view("pmi"));
      s.bind_blob(3, doubles_to_blob(analysis.vertex_pmi)).run();
    }
  }
  db_.prepare("INSERT INTO viewpoint_values (model_id, kind, vals) VALUES (?, ?, ?)")
      .bind(1, m.id)
      .bind(2, std::string_view("unstability"))
      .bind_blob(3, doubles_to_blob(unstability_values(analysis.descriptor)))
      .run();
  {
    auto s =
        db_.prepare("INSERT INTO tours (model_id, kind, step, viewpoint_id) VALUES (?, ?, ?, ?)");
    const std::pair<std::string_view, const std::vector<std::uint32_t>*> tours[] = {
        {"guided", &analysis.guided_tour}, {"exploratory", &analysis.exploratory_tour}};
    for (const auto& [kind, path] : tours) {
      for (std::size_t step = 0; step < path->size(); ++step) {
        s.reset();
        s.bind(1, m.id).bind(2, kind).bind(3, static_cast<std::int64_t>(step));
        s.bind(4, static_cast<std::int64_t>((*path)[step]));
        s.run();
      }
    }
  }
}

void SqliteStore::complete_reanalysis(std::int64_t job_id, const std::string& model_id,
                                      const ModelAnalysis& analysis,
                                      const std::string& signature_key) {
  std::lock_guard lock(mutex_);
  Transaction transaction(db_);
  db_.prepare("INSERT OR REPLACE INTO descriptors (model_id, record) VALUES (?, ?)")
      .bind(1, model_id)
      .bind_blob(2, to_blob(encode_descriptor(analysis.descriptor)))
      .run();
  db_.prepare(
         "INSERT OR REPLACE INTO signatures (model_id, signature, signature_key) VALUES (?, ?, ?)")
      .bind(1, model_id)
      .bind_blob(2, to_blob(encode_signature(analysis.signature)))
      .bind(3, signature_key)
      .run();
  db_.prepare("INSERT OR IGNORE INTO viewpoint_values (model_id, kind, vals) VALUES (?, ?, ?)")
      .bind(1, model_id)
      .bind(2, std::string_view("unstability"))
      .bind_blob(3, doubles_to_blob(unstability_values(analysis.descriptor)))
      .run();
  db_.prepare("DELETE FROM legacy_descriptors WHERE model_id = ?").bind(1, model_id).run();
  db_.prepare(
         "UPDATE jobs SET state = 'done', progress = 1, error = NULL, "
         "updated_at = strftime('%Y-%m-%dT%H:%M:%SZ', 'now') WHERE id = ?")
      .bind(1, job_id)
      .run();
  transaction.commit();
}

std::map<std::string, std::int64_t> SqliteStore::job_counts() {
  std::lock_guard lock(mutex_);
  std::map<std::string, std::int64_t> counts{
      {"pending", 0}, {"running", 0}, {"done", 0}, {"failed", 0}};
  auto s = db_.prepare("SELECT state, count(*) FROM jobs GROUP BY state");
  while (s.step()) counts[s.column_text(0)] = s.column_int(1);
  return counts;
}

}  // namespace vp::server
