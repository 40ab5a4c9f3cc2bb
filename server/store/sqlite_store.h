#pragma once
// The embedded store: models with all their descriptors, and ingestion jobs, in one SQLite file.
// Thread-safe: one connection, each operation under a lock (SQLite serializes writers anyway, and
// every operation here is short; the heavy work happens before the write). A second connection,
// with its own lock, answers the health probe, so /healthz never waits behind a long write.
#include <mutex>
#include <unordered_set>

#include "store/background_check.h"
#include "store/database.h"
#include "store/database_identity.h"
#include "store/disk_reserve.h"
#include "store/store.h"

namespace vp::server {

class SqliteStore final : public Store {
 public:
  /// Takes ownership of the database (a path or ":memory:"; see DatabaseOwner), refuses a file
  /// that is not a Viewpoint store or fails PRAGMA quick_check (vp::Error, the file untouched),
  /// then turns on WAL and applies the migrations. A file larger than `whole_check_bytes` has only
  /// its jobs checked first; the whole file is checked by start_background_checks, and what that
  /// finds fails check_health.
  explicit SqliteStore(const std::string& path,
                       std::uintmax_t whole_check_bytes = kWholeStartCheckBytes);
  ~SqliteStore() override;

  // Models.
  std::optional<ModelRecord> find_model(const std::string& id) override;
  std::vector<ModelRecord> list_models(const ModelListing& listing) override;
  std::size_t model_count() override;
  /// Deletes a model and all its rows; false if there was none. Works on a full disk: the space
  /// reserve is given back for it.
  bool delete_model(const std::string& id) override;
  std::optional<StoredDescriptor> descriptor(const std::string& id) override;
  /// The descriptor record alone (every sphere); nullopt if there is none.
  std::optional<Descriptor> descriptor_record(const std::string& id) override;
  /// Every stored signature in storage order, handed to `visit` in batches of up to `batch` rows
  /// (the index loads them at start-up without holding them all twice).
  void visit_signatures(std::size_t batch,
                        const std::function<void(std::vector<SignatureRow>&)>& visit) override;
  /// Replaces a model's signature (made again under other comparer settings).
  void replace_signature(const std::string& id, const HarmonicSignature& signature,
                         const std::string& key) override;
  /// Models that have no descriptor record (stored before version 3 of the schema).
  std::vector<ModelRecord> models_without_descriptor() override;
  std::vector<BestView> best_views(const std::string& id) override;
  std::optional<std::vector<std::byte>> thumbnail(const std::string& id) override;
  std::optional<std::vector<std::byte>> original_file(const std::string& id) override;
  /// kind: "saliency", "ao" or "pmi".
  std::optional<std::vector<double>> vertex_values(const std::string& id,
                                                   const std::string& kind) override;
  /// kind: "unstability".
  std::optional<std::vector<double>> viewpoint_values(const std::string& id,
                                                      const std::string& kind) override;
  /// kind: "guided" or "exploratory"; the viewpoint ids in tour order.
  std::optional<std::vector<std::uint32_t>> tour(const std::string& id,
                                                 const std::string& kind) override;
  /// Sets a model's up axis ("+Y", ...) or name; false if there is no such model.
  bool set_up_axis(const std::string& id, const std::string& up_axis) override;
  bool rename_model(const std::string& id, const std::string& name) override;
  /// Replaces the thumbnail if the model's up axis is still `drawn_with` (a later change of axis
  /// has its own job); false when it was not replaced.
  bool replace_thumbnail(const std::string& id, std::span<const std::uint8_t> png,
                         const std::string& drawn_with) override;
  /// The analysed geometry (binary PLY) stored at ingestion. A model stored before geometry was
  /// kept gets it from `compute` once: one caller computes and stores it while the others wait,
  /// then read it. nullopt when the model does not exist (or was deleted meanwhile).
  std::optional<std::vector<std::byte>> geometry(
      const std::string& id, const std::function<std::vector<std::byte>()>& compute) override;
  /// False for a stored model whose geometry is not stored yet (kept in memory: no database
  /// access, so the HTTP layer may ask before it decides where a request runs).
  bool geometry_stored(const std::string& id) const override;

  // Health.
  /// The number of stored models, read on the probe connection; throws vp::Error(unavailable)
  /// with the reason when the store is failing: the probe fails, or a corrupt page or an I/O
  /// error was met since start (those do not heal by themselves).
  std::size_t check_health() override;
  void start_background_checks() override;
  bool background_checks_pending() const override;
  /// SQLite failures since start on both connections.
  StoreErrorCounts error_counts() const override;

  // Jobs.
  /// A new pending job holding the upload and, when the upload was validated, the PLY of its
  /// analysed geometry.
  JobRecord create_job(const std::string& model_id, const std::string& name,
                       const std::string& content_hash, const std::string& format_hint,
                       std::span<const std::byte> upload, const std::string& up_axis = "",
                       std::span<const std::byte> geometry = {}) override;
  /// A new pending job recomputing a stored model's descriptor (from its stored file).
  JobRecord create_reanalysis_job(const ModelRecord& model) override;
  /// A pending job that draws a stored model's thumbnail again; an already pending one for the
  /// model is returned instead (it reads the axis when it runs).
  JobRecord thumbnail_job(const ModelRecord& model) override;
  std::optional<JobRecord> find_job(std::int64_t id) override;
  /// The most recent jobs, newest first.
  std::vector<JobRecord> recent_jobs(std::size_t limit) override;
  /// The pending or running reanalysis job of a model, if any.
  std::optional<JobRecord> active_reanalysis(const std::string& model_id) override;
  /// The pending or running ingestion job for this content, if any.
  std::optional<JobRecord> active_job_for_hash(const std::string& hash) override;
  /// The most recent finished ingestion job that produced this model.
  std::optional<JobRecord> last_done_job_for_model(const std::string& model_id) override;
  /// After a restart: running jobs become pending again; returns every pending job id, oldest
  /// first.
  std::vector<std::int64_t> requeue_unfinished_jobs() override;
  std::optional<std::vector<std::byte>> job_upload(std::int64_t id) override;
  /// The geometry PLY computed when the job was created (absent for jobs of older servers).
  std::optional<std::vector<std::byte>> job_geometry(std::int64_t id) override;
  void mark_job_running(std::int64_t id) override;
  void set_job_progress(std::int64_t id, double progress) override;
  void fail_job(std::int64_t id, const std::string& message) override;
  /// Marks a job done whose model is already stored (the same content arrived twice).
  void mark_job_done(std::int64_t id) override;
  /// Writes the model and all its rows (its geometry PLY when given) and marks the job done, in
  /// one transaction.
  void complete_job(std::int64_t job_id, const ModelRecord& model, std::span<const std::byte> file,
                    const ModelAnalysis& analysis, const std::string& signature_key,
                    std::span<const std::byte> geometry = {}) override;
  /// Writes a reanalysed model's descriptor record and signature and marks the job done, in one
  /// transaction.
  void complete_reanalysis(std::int64_t job_id, const std::string& model_id,
                           const ModelAnalysis& analysis,
                           const std::string& signature_key) override;
  std::map<std::string, std::int64_t> job_counts() override;
  /// Writes models and all their rows in one transaction, without jobs.
  void insert_models(std::span<const NewModel> models, const std::string& signature_key) override;

 private:
  void write_model_locked(const ModelRecord& model, std::span<const std::byte> file,
                          const ModelAnalysis& analysis, const std::string& signature_key,
                          std::span<const std::byte> geometry);
  /// After a transaction that wrote this much, the WAL is checkpointed and truncated.
  static constexpr std::size_t kLargeWrite = 4 << 20;
  void after_write(std::size_t bytes);

  DatabaseOwner owner_;
  std::mutex mutex_;
  Database db_;
  DiskReserve reserve_;  ///< given back when a deletion meets a full disk
  std::mutex probe_mutex_;
  std::unique_ptr<Database> probe_;                    ///< files only; :memory: probes db_ itself
  std::unique_ptr<BackgroundCheck> background_check_;  ///< large files only
  std::mutex geometry_mutex_;                          ///< one lazy geometry computation at a time
  mutable std::mutex missing_geometry_mutex_;
  std::unordered_set<std::string> missing_geometry_;  ///< models stored without their geometry
  void note_geometry(const std::string& id, bool stored);
};

}  // namespace vp::server
