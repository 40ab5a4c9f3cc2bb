#pragma once
// Services on a fresh database with small analysis settings (162 viewpoints, 160x120), and mesh
// files as bytes, for handler tests that need no sockets.
#include <memory>
#include <string>

#include "http/message.h"
#include "mesh/mesh.h"
#include "services.h"

namespace vp::server::test {

/// Small, fast ingestion settings.
ServiceSettings small_settings();

/// A complete set of services; `database` ":memory:" or a path. Workers run for real.
class ServerFixture {
 public:
  explicit ServerFixture(ServiceSettings settings = small_settings(),
                         const std::string& database = ":memory:");
  ~ServerFixture();

  Services& services() { return *services_; }
  ServiceSettings& settings() { return settings_; }
  Store& store() { return *store_; }
  ModelIndex& index() { return *index_; }
  WorkerPool& workers() { return *workers_; }
  ParsedUploads& parsed_uploads() { return parsed_uploads_; }

  /// Runs a request through the router.
  Response request(const std::string& method, const std::string& target, std::string body = "",
                   std::map<std::string, std::string> headers = {});
  /// Uploads, waits for the job and returns the model id (the test fails if the job fails).
  std::string ingest(const std::string& obj_text, const std::string& name);

 private:
  ServiceSettings settings_;
  std::unique_ptr<Store> store_;
  std::unique_ptr<ModelIndex> index_;
  std::unique_ptr<Metrics> metrics_;
  std::unique_ptr<SimilaritySearch> search_;
  std::unique_ptr<Services> services_;
  ParsedUploads parsed_uploads_{kParsedUploadsBudget};
  std::unique_ptr<WorkerPool> workers_;
};

/// The mesh as OBJ text.
std::string obj_text(const Mesh& mesh);

}  // namespace vp::server::test
