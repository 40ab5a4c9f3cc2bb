// Expensive requests over real HTTP on loopback: they run on their own bounded pool, so /healthz
// and cheap reads answer while queries are being analysed, and beyond the bound they are refused
// at once with 503, Retry-After and a JSON error; the viewer's geometry is stored at ingestion and
// served without parsing the original file again.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "database_file.h"
#include "mesh/procedural.h"
#include "server_fixture.h"
#include "server_process.h"
#include "support/test_paths.h"

namespace vp::server::test {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

std::string temp_path(const std::string& tag) {
  return (vp::test::temporary_directory(tag) / "viewpoint.db").string();
}

/// Settings under which one query takes a second or more (642 viewpoints, 320x240).
std::vector<std::string> slow_query_args(const std::string& tag) {
  auto args = small_server_args(temp_path(tag));
  args.insert(args.end(), {"--viewpoints", "642", "--resolution", "320x240"});
  return args;
}

const std::string& query_mesh() {
  static const std::string obj = obj_text(make_torus(1.0, 0.35, 48, 24));
  return obj;
}

TEST(HeavyRequests, HealthAndCheapReadsAnswerWhileQueriesAreAnalysed) {
  auto args = slow_query_args("heavy-health");
  // One thread for cheap requests: if a query ran there, /healthz would wait for it.
  args.insert(args.end(), {"--handler-threads", "1", "--heavy-threads", "1"});
  ServerProcess server(args, temp_path("heavy-health-log") + ".log");
  std::atomic<int> finished{0};
  std::vector<Clock::time_point> done(3);
  std::vector<int> statuses(3);
  std::jthread queries([&] {
    run_in_threads(3, [&](std::size_t i) {
      statuses[i] = server.post("/api/query?k=1", query_mesh()).status;
      done[i] = Clock::now();
      ++finished;
    });
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  // Three queries wait for the one heavy thread: the last ends two analyses from now at least.
  ASSERT_EQ(finished.load(), 0) << "a query finished within 300 ms: too fast to test with";
  const auto probing = Clock::now();
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(server.get("/healthz").status, 200);
    EXPECT_EQ(server.get("/api/models").status, 200);
  }
  const auto probed = Clock::now();
  const int finished_while_probing = finished.load();
  queries.join();
  for (const int status : statuses) EXPECT_EQ(status, 200);
  EXPECT_LT(finished_while_probing, 3) << "the probes waited for every query";
  const auto last = *std::max_element(done.begin(), done.end());
  EXPECT_LT(probed, last) << "/healthz answered only after the last query";
  std::printf("20 cheap requests in %.1f ms while 3 queries took %.1f s\n",
              std::chrono::duration<double, std::milli>(probed - probing).count(),
              std::chrono::duration<double>(last - probing).count());
}

TEST(HeavyRequests, BeyondTheBoundAnExpensiveRequestIsRefusedAtOnce) {
  auto args = slow_query_args("heavy-bound");
  args.insert(args.end(), {"--heavy-threads", "1", "--max-heavy-requests", "1"});
  ServerProcess server(args, temp_path("heavy-bound-log") + ".log");
  std::atomic<bool> first_done{false};
  int first_status = 0;
  std::jthread first([&] {
    first_status = server.post("/api/query?k=1", query_mesh()).status;
    first_done = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_FALSE(first_done.load()) << "the first query finished within 300 ms";
  const auto refused = server.post("/api/query?k=1", query_mesh());
  const auto upload = server.post("/api/models?name=cube", obj_text(make_cube()));
  const bool first_still_running = !first_done.load();
  EXPECT_EQ(refused.status, 503) << refused.body;
  EXPECT_TRUE(refused.headers.count("retry-after"));
  EXPECT_EQ(parse_or_null(refused)["error"]["code"], "unavailable") << refused.body;
  EXPECT_EQ(upload.status, 503) << upload.body;
  // Cheap requests are not counted against the bound.
  EXPECT_EQ(server.get("/healthz").status, 200);
  EXPECT_EQ(server.get("/api/models").status, 200);
  EXPECT_TRUE(first_still_running);
  first.join();
  EXPECT_EQ(first_status, 200);
  // Once the first is answered, the next is admitted.
  EXPECT_EQ(server.post("/api/models?name=cube", obj_text(make_cube())).status, 202);
  EXPECT_NE(server.get("/metrics").body.find("status=\"503\""), std::string::npos);
}

long sqlite_count(const std::string& path, const std::string& sql) {
  return std::stol(sqlite_scalar(path, sql));
}

TEST(HeavyRequests, GeometryIsStoredAtIngestionAndNeverParsedPerRequest) {
  const std::string db = temp_path("heavy-geometry");
  ServerProcess server(small_server_args(db), db + ".log");
  const auto reply = server.post("/api/models?name=torus", obj_text(make_torus(1.0, 0.3, 24, 12)));
  ASSERT_EQ(reply.status, 202) << reply.body;
  const std::string id = parse_or_null(reply)["id"];
  const long job = parse_or_null(reply)["job"];
  for (int i = 0; i < 400; ++i) {
    if (parse_or_null(server.get("/api/jobs/" + std::to_string(job)))["state"] == "done") break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_EQ(sqlite_count(db, "SELECT count(*) FROM model_geometry"), 1);
  EXPECT_EQ(sqlite_count(db, "SELECT count(*) FROM jobs WHERE geometry IS NOT NULL"), 0);
  const auto geometry = server.get("/api/models/" + id + "/geometry");
  ASSERT_EQ(geometry.status, 200);
  const json model = parse_or_null(server.get("/api/models/" + id));
  EXPECT_NE(
      geometry.body.find("element vertex " + std::to_string(model["mesh"]["vertices"].get<long>())),
      std::string::npos);
  // A model stored before geometry was kept gets it once, on its first request, and keeps it.
  sqlite_execute(db, "DELETE FROM model_geometry");
  EXPECT_EQ(server.get("/api/models/" + id + "/geometry").body, geometry.body);
  EXPECT_EQ(sqlite_count(db, "SELECT count(*) FROM model_geometry"), 1);
  // Served from the store: without the original file it still answers, the same bytes.
  sqlite_execute(db, "DELETE FROM model_files");
  const auto again = server.get("/api/models/" + id + "/geometry");
  EXPECT_EQ(again.status, 200);
  EXPECT_EQ(again.body, geometry.body);
  // Deleting the model deletes its geometry.
  EXPECT_EQ(server.del("/api/models/" + id).status, 200);
  EXPECT_EQ(server.get("/api/models/" + id + "/geometry").status, 404);
  EXPECT_EQ(sqlite_count(db, "SELECT count(*) FROM model_geometry"), 0);
}

}  // namespace
}  // namespace vp::server::test
