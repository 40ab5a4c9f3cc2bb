#pragma once
// The server's storage: models with all their descriptors, and ingestion jobs. One interface, two
// back ends: SQLite in one file (store/sqlite_store.h, the default) and PostgreSQL shared by many
// servers (store/postgres_store.h); open_store (store/open_store.h) picks one from --db. Every
// implementation is thread-safe and writes a model with all its rows in one transaction.
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "pipeline/ingest.h"
#include "store/store_errors.h"

namespace vp::server {

struct ModelRecord {
  std::string id;
  std::string name;
  std::string content_hash;
  std::string format;
  std::string created_at;
  std::int64_t file_size = 0;
  std::int64_t triangles = 0;
  std::int64_t vertices = 0;
  double area = 0;
  std::int64_t input_triangles = 0;
  std::int64_t degenerate_dropped = 0;
  Vec3 center;
  double radius = 0;
  int viewpoints = 0;
  int width = 0;
  int height = 0;
  ChannelTotals totals;
  std::string up_axis = "+Y";  ///< up in its pictures: "+X", "-X", "+Y", "-Y", "+Z" or "-Z"
};

/// Where a page of the models starts: after the model of (created_at, id), in listing order.
struct ModelCursor {
  std::string created_at;
  std::string id;
};

/// Which models to list, oldest first (created_at, then id).
struct ModelListing {
  std::optional<ModelCursor> after;  ///< only those after it (none: from the oldest)
  std::string name;                  ///< only names containing it, ASCII case ignored ("": all)
  std::size_t limit = std::numeric_limits<std::size_t>::max();  ///< at most this many
};

struct StoredDescriptor {
  Descriptor descriptor;        ///< every sphere (the versioned record)
  HarmonicSignature signature;  ///< what queries compare
  std::string signature_key;    ///< the comparer settings the signature was made with
};

/// A model's signature as the index loads it: the encoded signature (decoded by the caller, in
/// parallel) and the model's name.
struct SignatureRow {
  std::string id;
  std::string name;
  std::vector<std::uint8_t> signature;  ///< encode_signature's bytes
  std::string signature_key;
};

/// A model written directly, without an ingestion job (bench_server's synthetic stores).
struct NewModel {
  ModelRecord record;
  const ModelAnalysis* analysis = nullptr;
  std::span<const std::byte> file;
};

enum class JobState { pending, running, done, failed };
const char* to_string(JobState state);
/// The stored names back; an unknown state is a bug (internal), an unknown kind an ingestion.
JobState parse_job_state(const std::string& text);

/// What a job does: ingest an upload, recompute a stored model's descriptor from its file, or
/// draw its thumbnail again.
enum class JobKind { ingest, reanalyze, thumbnail };
const char* to_string(JobKind kind);
JobKind parse_job_kind(const std::string& text);

struct JobRecord {
  std::int64_t id = 0;
  std::string model_id;
  std::string name;
  std::string content_hash;
  std::string format_hint;
  JobKind kind = JobKind::ingest;
  JobState state = JobState::pending;
  double progress = 0;
  std::optional<std::string> error;
  std::optional<std::string> up_axis;  ///< ingest: the thumbnail's up axis (else the format's)
};

class Store {
 public:
  Store() = default;
  virtual ~Store() = default;
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  /// True when other servers use the same store (PostgreSQL): jobs are claimed from it by the
  /// workers of any node rather than queued in this process, and a lost connection
  /// (vp::Error(unavailable)) is a pause, not an answer.
  virtual bool shared() const { return false; }

  // Models.
  virtual std::optional<ModelRecord> find_model(const std::string& id) = 0;
  /// The models `listing` selects, oldest first; a page reads only its rows (an index on
  /// (created_at, id)), however many models there are.
  virtual std::vector<ModelRecord> list_models(const ModelListing& listing) = 0;
  virtual std::size_t model_count() = 0;
  /// Deletes a model and all its rows; false if there was none. Works on a full disk: the space
  /// reserve is given back for it.
  virtual bool delete_model(const std::string& id) = 0;
  virtual std::optional<StoredDescriptor> descriptor(const std::string& id) = 0;
  /// The descriptor record alone (every sphere); nullopt if there is none.
  virtual std::optional<Descriptor> descriptor_record(const std::string& id) = 0;
  /// Every stored signature in storage order, handed to `visit` in batches of up to `batch` rows
  /// (the index loads them at start-up without holding them all twice).
  virtual void visit_signatures(std::size_t batch,
                                const std::function<void(std::vector<SignatureRow>&)>& visit) = 0;
  /// Replaces a model's signature (made again under other comparer settings).
  virtual void replace_signature(const std::string& id, const HarmonicSignature& signature,
                                 const std::string& key) = 0;
  /// Models that have no descriptor record (stored before version 3 of the schema).
  virtual std::vector<ModelRecord> models_without_descriptor() = 0;
  virtual std::vector<BestView> best_views(const std::string& id) = 0;
  virtual std::optional<std::vector<std::byte>> thumbnail(const std::string& id) = 0;
  virtual std::optional<std::vector<std::byte>> original_file(const std::string& id) = 0;
  /// kind: "saliency", "ao" or "pmi".
  virtual std::optional<std::vector<double>> vertex_values(const std::string& id,
                                                           const std::string& kind) = 0;
  /// kind: "unstability".
  virtual std::optional<std::vector<double>> viewpoint_values(const std::string& id,
                                                              const std::string& kind) = 0;
  /// kind: "guided" or "exploratory"; the viewpoint ids in tour order.
  virtual std::optional<std::vector<std::uint32_t>> tour(const std::string& id,
                                                         const std::string& kind) = 0;
  /// Sets a model's up axis ("+Y", ...) or name; false if there is no such model.
  virtual bool set_up_axis(const std::string& id, const std::string& up_axis) = 0;
  virtual bool rename_model(const std::string& id, const std::string& name) = 0;
  /// Replaces the thumbnail if the model's up axis is still `drawn_with` (a later change of axis
  /// has its own job); false when it was not replaced.
  virtual bool replace_thumbnail(const std::string& id, std::span<const std::uint8_t> png,
                                 const std::string& drawn_with) = 0;
  /// The analysed geometry (binary PLY) stored at ingestion. A model stored before geometry was
  /// kept gets it from `compute` once: one caller computes and stores it while the others wait,
  /// then read it. nullopt when the model does not exist (or was deleted meanwhile).
  virtual std::optional<std::vector<std::byte>> geometry(
      const std::string& id, const std::function<std::vector<std::byte>()>& compute) = 0;
  /// False for a stored model whose geometry is not stored yet (kept in memory: no database
  /// access, so the HTTP layer may ask before it decides where a request runs).
  virtual bool geometry_stored(const std::string& id) const = 0;

  // Health.
  /// The number of stored models, read on the probe connection; throws vp::Error(unavailable)
  /// with the reason when the store is failing: the probe fails, or a corrupt page or an I/O
  /// error was met since start (those do not heal by themselves).
  virtual std::size_t check_health() = 0;
  /// Starts what checks the store in the background once the server has loaded what it needs
  /// (the SQLite store: the whole-file check of a large store); nothing by default.
  virtual void start_background_checks() {}
  /// Whether a background check has yet to finish (what it finds fails check_health then).
  virtual bool background_checks_pending() const { return false; }
  /// SQLite failures since start on both connections.
  virtual StoreErrorCounts error_counts() const = 0;

  // Jobs.
  /// A new pending job holding the upload and, when the upload was validated, the PLY of its
  /// analysed geometry.
  virtual JobRecord create_job(const std::string& model_id, const std::string& name,
                               const std::string& content_hash, const std::string& format_hint,
                               std::span<const std::byte> upload, const std::string& up_axis = "",
                               std::span<const std::byte> geometry = {}) = 0;
  /// A new pending job recomputing a stored model's descriptor (from its stored file).
  virtual JobRecord create_reanalysis_job(const ModelRecord& model) = 0;
  /// A pending job that draws a stored model's thumbnail again; an already pending one for the
  /// model is returned instead (it reads the axis when it runs).
  virtual JobRecord thumbnail_job(const ModelRecord& model) = 0;
  virtual std::optional<JobRecord> find_job(std::int64_t id) = 0;
  /// The most recent jobs, newest first.
  virtual std::vector<JobRecord> recent_jobs(std::size_t limit) = 0;
  /// The pending or running reanalysis job of a model, if any.
  virtual std::optional<JobRecord> active_reanalysis(const std::string& model_id) = 0;
  /// The pending or running ingestion job for this content, if any.
  virtual std::optional<JobRecord> active_job_for_hash(const std::string& hash) = 0;
  /// The most recent finished ingestion job that produced this model.
  virtual std::optional<JobRecord> last_done_job_for_model(const std::string& model_id) = 0;
  /// After a restart: running jobs become pending again; returns every pending job id, oldest
  /// first.
  virtual std::vector<std::int64_t> requeue_unfinished_jobs() = 0;
  virtual std::optional<std::vector<std::byte>> job_upload(std::int64_t id) = 0;
  /// The geometry PLY computed when the job was created (absent for jobs of older servers).
  virtual std::optional<std::vector<std::byte>> job_geometry(std::int64_t id) = 0;
  virtual void mark_job_running(std::int64_t id) = 0;
  virtual void set_job_progress(std::int64_t id, double progress) = 0;
  virtual void fail_job(std::int64_t id, const std::string& message) = 0;
  /// Marks a job done whose model is already stored (the same content arrived twice).
  virtual void mark_job_done(std::int64_t id) = 0;
  /// Writes the model and all its rows (its geometry PLY when given) and marks the job done, in
  /// one transaction.
  virtual void complete_job(std::int64_t job_id, const ModelRecord& model,
                            std::span<const std::byte> file, const ModelAnalysis& analysis,
                            const std::string& signature_key,
                            std::span<const std::byte> geometry = {}) = 0;
  /// Writes a reanalysed model's descriptor record and signature and marks the job done, in one
  /// transaction.
  virtual void complete_reanalysis(std::int64_t job_id, const std::string& model_id,
                                   const ModelAnalysis& analysis,
                                   const std::string& signature_key) = 0;
  virtual std::map<std::string, std::int64_t> job_counts() = 0;
  /// Writes models and all their rows in one transaction, without jobs.
  virtual void insert_models(std::span<const NewModel> models,
                             const std::string& signature_key) = 0;
};

/// The stored record of an analysis (id, name, hash and file size from the upload).
ModelRecord model_record(const std::string& id, const std::string& name, const std::string& hash,
                         std::int64_t file_size, const ModelAnalysis& analysis);

}  // namespace vp::server
