#pragma once
// The shared store: the same records as SqliteStore in a PostgreSQL database that many servers use
// at once (API nodes and ingestion workers, --role). Besides the Store interface it hands out jobs
// under leases (claim_job, renew_lease: a worker that dies loses its job to another after the
// lease) and the log of model changes that every node's in-memory index follows (changes_since;
// store/postgres_change_feed.h wakes the follower). A lost connection is vp::Error(unavailable),
// and the next operation connects again.
#include <chrono>
#include <mutex>
#include <unordered_set>

#include "store/postgres_connection.h"
#include "store/store.h"

namespace vp::server {

/// One entry of the change log: a model whose signature or name changed (`row` holds its current
/// signature) or that is gone (`row` empty).
struct ModelChange {
  std::int64_t seq = 0;
  std::string id;
  std::optional<SignatureRow> row;
};

class PostgresStore final : public Store {
 public:
  /// `url`: postgresql://USER@HOST:PORT/DBNAME. Connects, applies the migrations of
  /// schema/sql/postgresql (one server at a time, under an advisory lock); throws
  /// vp::Error(unavailable) when the database cannot be reached.
  explicit PostgresStore(const std::string& url, std::size_t connections = 8);
  ~PostgresStore() override;

  bool shared() const override { return true; }

  std::optional<ModelRecord> find_model(const std::string& id) override;
  std::vector<ModelRecord> list_models(const ModelListing& listing) override;
  std::size_t model_count() override;
  bool delete_model(const std::string& id) override;
  std::optional<StoredDescriptor> descriptor(const std::string& id) override;
  std::optional<Descriptor> descriptor_record(const std::string& id) override;
  void visit_signatures(std::size_t batch,
                        const std::function<void(std::vector<SignatureRow>&)>& visit) override;
  void replace_signature(const std::string& id, const HarmonicSignature& signature,
                         const std::string& key) override;
  std::vector<ModelRecord> models_without_descriptor() override;
  std::vector<BestView> best_views(const std::string& id) override;
  std::optional<std::vector<std::byte>> thumbnail(const std::string& id) override;
  std::optional<std::vector<std::byte>> original_file(const std::string& id) override;
  std::optional<std::vector<double>> vertex_values(const std::string& id,
                                                   const std::string& kind) override;
  std::optional<std::vector<double>> viewpoint_values(const std::string& id,
                                                      const std::string& kind) override;
  std::optional<std::vector<std::uint32_t>> tour(const std::string& id,
                                                 const std::string& kind) override;
  bool set_up_axis(const std::string& id, const std::string& up_axis) override;
  bool rename_model(const std::string& id, const std::string& name) override;
  bool replace_thumbnail(const std::string& id, std::span<const std::uint8_t> png,
                         const std::string& drawn_with) override;
  std::optional<std::vector<std::byte>> geometry(
      const std::string& id, const std::function<std::vector<std::byte>()>& compute) override;
  /// Known only for models stored without geometry by this server or before it started.
  bool geometry_stored(const std::string& id) const override;

  std::size_t check_health() override;
  StoreErrorCounts error_counts() const override;

  JobRecord create_job(const std::string& model_id, const std::string& name,
                       const std::string& content_hash, const std::string& format_hint,
                       std::span<const std::byte> upload, const std::string& up_axis = "",
                       std::span<const std::byte> geometry = {}) override;
  JobRecord create_reanalysis_job(const ModelRecord& model) override;
  JobRecord thumbnail_job(const ModelRecord& model) override;
  std::optional<JobRecord> find_job(std::int64_t id) override;
  std::vector<JobRecord> recent_jobs(std::size_t limit) override;
  std::optional<JobRecord> active_reanalysis(const std::string& model_id) override;
  std::optional<JobRecord> active_job_for_hash(const std::string& hash) override;
  std::optional<JobRecord> last_done_job_for_model(const std::string& model_id) override;
  /// Running jobs whose lease ran out become pending; returns every pending job id, oldest first.
  std::vector<std::int64_t> requeue_unfinished_jobs() override;
  std::optional<std::vector<std::byte>> job_upload(std::int64_t id) override;
  std::optional<std::vector<std::byte>> job_geometry(std::int64_t id) override;
  void mark_job_running(std::int64_t id) override;
  void set_job_progress(std::int64_t id, double progress) override;
  /// A job already done (by another worker that took it over) stays done.
  void fail_job(std::int64_t id, const std::string& message) override;
  void mark_job_done(std::int64_t id) override;
  /// A job another worker finished meanwhile, or a model already stored, writes nothing twice.
  void complete_job(std::int64_t job_id, const ModelRecord& model, std::span<const std::byte> file,
                    const ModelAnalysis& analysis, const std::string& signature_key,
                    std::span<const std::byte> geometry = {}) override;
  void complete_reanalysis(std::int64_t job_id, const std::string& model_id,
                           const ModelAnalysis& analysis,
                           const std::string& signature_key) override;
  std::map<std::string, std::int64_t> job_counts() override;
  void insert_models(std::span<const NewModel> models, const std::string& signature_key) override;

  // Shared jobs.
  /// Claims the oldest pending job, or a running one whose lease ran out, for `worker` until now
  /// + `lease`; nullopt when there is none. A job claimed `max_attempts` times whose lease ran
  /// out again fails with that reason instead (an input that kills its workers).
  std::optional<JobRecord> claim_job(const std::string& worker, std::chrono::seconds lease,
                                     int max_attempts);
  /// Extends the lease; false when `worker` no longer holds the job (it was taken over or ended).
  bool renew_lease(std::int64_t job, const std::string& worker, std::chrono::seconds lease);
  /// Gives a claimed job back (pending) at shutdown, if `worker` still holds it.
  void release_job(std::int64_t job, const std::string& worker);

  // The change log.
  /// The last change's seq (0 when none).
  std::int64_t last_change();
  /// Changes after `seq` in order, at most `limit`, each with the model's current signature.
  std::vector<ModelChange> changes_since(std::int64_t seq, std::size_t limit);

  const std::string& url() const { return pool_.url(); }

 private:
  void write_model(pqxx::work& w, const ModelRecord& model, std::span<const std::byte> file,
                   const ModelAnalysis& analysis, const std::string& signature_key,
                   std::span<const std::byte> geometry);
  void note_geometry(const std::string& id, bool stored);

  PostgresPool pool_;
  PostgresPool probe_;  ///< /healthz never waits for a lent connection
  mutable std::mutex missing_geometry_mutex_;
  std::unordered_set<std::string> missing_geometry_;
};

}  // namespace vp::server
