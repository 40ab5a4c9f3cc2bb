#include "server_fixture.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sstream>

#include "index/prepare_index.h"
#include "jobs/ingestion_job.h"
#include "routes/router.h"
#include "sphere/viewpoint_sphere.h"
#include "store/sqlite_store.h"

namespace vp::server::test {

ServiceSettings small_settings() {
  ServiceSettings settings;
  settings.ingest.channel.viewpoints = 162;
  settings.ingest.channel.visibility.width = 160;
  settings.ingest.channel.visibility.height = 120;
  settings.ingest.thumbnail_size = 64;
  settings.web_root = "";
  return settings;
}

ServerFixture::ServerFixture(ServiceSettings settings, const std::string& database)
    : settings_(std::move(settings)) {
  store_ = std::make_unique<SqliteStore>(database);
  const Comparer comparer(level_for_viewpoint_count(settings_.ingest.channel.viewpoints),
                          settings_.similarity);
  index_ = std::make_unique<ModelIndex>(comparer, settings_.index_precision);
  metrics_ = std::make_unique<Metrics>();
  search_ = std::make_unique<SimilaritySearch>(comparer, settings_.search, *index_);
  prepare_index(*store_, *index_, comparer);
  services_ = std::make_unique<Services>(
      Services{settings_, *store_, *index_, *search_, *metrics_, nullptr});
  workers_ = std::make_unique<WorkerPool>(
      settings_.workers, settings_.queue_capacity,
      [this](std::int64_t job, std::chrono::duration<double> waited) {
        run_ingestion_job(job, waited, *services_, [this] { return workers_->stopping(); });
      });
  services_->workers = workers_.get();
  services_->parsed_uploads = &parsed_uploads_;
  resume_unfinished_jobs(*services_);
}

ServerFixture::~ServerFixture() {
  workers_->stop();
}

Response ServerFixture::request(const std::string& method, const std::string& target,
                                std::string body, std::map<std::string, std::string> headers) {
  Request request;
  request.method = method;
  request.target = target;
  request.body = std::move(body);
  request.headers = std::move(headers);
  return handle_request(request, *services_);
}

std::string ServerFixture::ingest(const std::string& obj, const std::string& name) {
  const Response accepted = request("POST", "/api/models?name=" + name, obj);
  EXPECT_TRUE(accepted.status == 202 || accepted.status == 200) << accepted.body;
  const auto json = nlohmann::json::parse(accepted.body);
  workers_->wait_idle();
  if (!json["job"].is_null()) {
    const Response job = request("GET", "/api/jobs/" + std::to_string(json["job"].get<long>()));
    EXPECT_EQ(nlohmann::json::parse(job.body)["state"], "done") << job.body;
  }
  return json["id"];
}

std::string obj_text(const Mesh& mesh) {
  std::ostringstream out;
  out.precision(17);
  for (const Vec3& v : mesh.vertices) out << "v " << v.x << " " << v.y << " " << v.z << "\n";
  for (const Triangle& t : mesh.triangles) {
    out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  }
  return out.str();
}

}  // namespace vp::server::test
