// Two API nodes and two ingestion workers on one throwaway PostgreSQL cluster, over real HTTP:
// uploads spread over both API nodes, a worker SIGKILLed while it holds a job, the database
// stopped and started again mid-run. Afterwards every upload is one whole model, none twice, and
// both nodes answer the same /similar lists; a model stored through one node answers on the other
// within 2 s, and a deletion disappears likewise.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "mesh/procedural.h"
#include "postgres_cluster.h"
#include "server_fixture.h"
#include "server_process.h"
#include "support/test_paths.h"

namespace vp::server::test {
namespace {

using Clock = std::chrono::steady_clock;

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> node_args(const std::string& url, const std::string& role) {
  auto args = small_server_args(url);
  args.insert(args.end(), {"--role", role, "--lease-seconds", "3", "--log-level", "info"});
  return args;
}

/// GET that survives the server's 503s and connection hiccups: nullopt instead.
std::optional<nlohmann::json> try_get(const ServerProcess& node, const std::string& target) {
  try {
    const auto reply = node.get(target);
    if (reply.status != 200) return std::nullopt;
    return parse_or_null(reply);
  } catch (const std::runtime_error&) {
    return std::nullopt;
  }
}

/// The ids and distances of a /similar answer, rounded so that both nodes compare equal.
std::vector<std::pair<std::string, long>> ranking(const nlohmann::json& similar) {
  std::vector<std::pair<std::string, long>> out;
  for (const auto& match : similar) {
    out.emplace_back(match["id"], std::lround(match["d"].get<double>() * 1e6));
  }
  return out;
}

/// Polls until `done` holds (true) or `seconds` pass (false).
bool eventually(double seconds, const std::function<bool()>& done) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < deadline) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return done();
}

std::vector<Mesh> distinct_meshes() {
  std::vector<Mesh> meshes;
  for (int i = 0; i < 4; ++i) meshes.push_back(make_torus(1.0, 0.25 + 0.05 * i, 24 + 4 * i, 12));
  for (int i = 0; i < 4; ++i) meshes.push_back(make_box(1.0, 0.4 + 0.15 * i, 0.3, 2));
  return meshes;
}

TEST(MultiNode, EveryUploadIsOneModelSeenByEveryNodeThroughAWorkerKillAndADatabaseRestart) {
  PostgresCluster cluster;
  if (!cluster.unavailable().empty()) {
    GTEST_SKIP() << "PostgreSQL cannot be started: " << cluster.unavailable();
  }
  const std::string url = cluster.create_database("nodes");
  const std::string logs = (vp::test::binary_dir() / "Testing").string();
  const std::string w1_log = logs + "/multi_node_worker1.log";
  ServerProcess a(node_args(url, "api"), logs + "/multi_node_api_a.log");
  ServerProcess b(node_args(url, "api"), logs + "/multi_node_api_b.log");
  auto worker1 = std::make_unique<ServerProcess>(node_args(url, "worker"), w1_log);
  ServerProcess worker2(node_args(url, "worker"), logs + "/multi_node_worker2.log");
  // A worker answers its probes and nothing else.
  EXPECT_EQ(worker2.get("/healthz").status, 200);
  EXPECT_EQ(worker2.get("/metrics").status, 200);
  EXPECT_EQ(worker2.get("/api/models").status, 404);

  const auto meshes = distinct_meshes();
  std::vector<std::string> ids;
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    const ServerProcess& node = i % 2 ? b : a;
    const auto reply = node.post("/api/models?name=m" + std::to_string(i), obj_text(meshes[i]));
    ASSERT_EQ(reply.status, 202) << reply.body;
    ids.push_back(parse_or_null(reply)["id"]);
  }
  // Worker 1 killed while it holds a job: the job is worker 2's after the lease.
  ASSERT_TRUE(eventually(60, [&] {
    return read_file(w1_log).find("claimed job") != std::string::npos;
  })) << read_file(w1_log);
  worker1->kill();
  // The database stopped mid-run: API nodes answer 503 with a reason and Retry-After.
  cluster.stop();
  const auto health = a.get("/healthz");
  EXPECT_EQ(health.status, 503) << health.body;
  EXPECT_NE(health.body.find("unavailable"), std::string::npos) << health.body;
  EXPECT_TRUE(parse_or_null(health).contains("error")) << health.body;
  EXPECT_TRUE(health.headers.contains("retry-after"));
  EXPECT_EQ(b.get("/api/models").status, 503);
  std::this_thread::sleep_for(std::chrono::seconds(2));
  cluster.start();
  ASSERT_TRUE(cluster.unavailable().empty()) << cluster.unavailable();
  EXPECT_TRUE(eventually(20, [&] { return a.get("/healthz").status == 200; }));

  // Every upload ingested (worker 2 alone now), each once.
  ASSERT_TRUE(eventually(150, [&] {
    const auto jobs = try_get(a, "/api/jobs");
    if (!jobs) return false;
    std::size_t done = 0;
    for (const auto& job : *jobs) done += job["state"] == "done";
    return done == ids.size();
  })) << try_get(a, "/api/jobs").value_or(nlohmann::json()).dump();
  for (const ServerProcess* node : {&a, &b}) {
    const auto models = try_get(*node, "/api/models");
    ASSERT_TRUE(models);
    std::set<std::string> listed;
    for (const auto& model : *models) listed.insert(model["id"].get<std::string>());
    EXPECT_EQ(models->size(), ids.size());
    EXPECT_EQ(listed, std::set<std::string>(ids.begin(), ids.end()));
  }
  // Both nodes' indexes hold every model and rank alike.
  for (const std::string& id : ids) {
    const std::string target = "/api/models/" + id + "/similar?k=20";
    ASSERT_TRUE(eventually(2,
                           [&] {
                             const auto on_a = try_get(a, target);
                             const auto on_b = try_get(b, target);
                             return on_a && on_b && on_a->size() == ids.size() &&
                                    ranking(*on_a) == ranking(*on_b);
                           }))
        << try_get(a, target).value_or(nlohmann::json()).dump() << "\n"
        << try_get(b, target).value_or(nlohmann::json()).dump();
  }

  // Upload on A, answer on B; delete on B, gone on A: each within 2 s.
  const auto reply = a.post("/api/models?name=late", obj_text(make_cylinder(0.5, 1.5, 20)));
  ASSERT_EQ(reply.status, 202) << reply.body;
  const std::string late = parse_or_null(reply)["id"];
  ASSERT_EQ(wait_for_job(a, parse_or_null(reply)["job"])["state"], "done");
  const auto stored = Clock::now();
  EXPECT_TRUE(
      eventually(2, [&] { return b.get("/api/models/" + late + "/similar?k=1").status == 200; }));
  std::printf("upload on A to answer on B: %.0f ms after the job was done\n",
              std::chrono::duration<double, std::milli>(Clock::now() - stored).count());
  ASSERT_EQ(b.del("/api/models/" + ids[0]).status, 200);
  EXPECT_TRUE(
      eventually(2, [&] { return a.get("/api/models/" + ids[0] + "/similar?k=1").status == 404; }));
}

}  // namespace
}  // namespace vp::server::test
