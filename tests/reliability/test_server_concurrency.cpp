// Concurrent uploads, queries, listings and deletions against one server: every request gets a
// well-formed answer, the index and the store agree afterwards, and the server's log carries no
// sanitizer report (this test is labelled tsan: `make tsan` runs it against a ThreadSanitizer
// build of the server).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "mesh/procedural.h"
#include "reliability/bad_corpus.h"
#include "server_fixture.h"
#include "server_process.h"
#include "support/test_paths.h"

namespace vp::server::test {
namespace {

using nlohmann::json;

json parse_or_null(const std::string& body) {
  return json::parse(body, nullptr, false);
}

TEST(ServerConcurrency, MixedRequestsFromManyThreads) {
  const auto dir = vp::test::temporary_directory("concurrency");
  const std::string log = (dir / "server.log").string();
  auto args = small_server_args((dir / "viewpoint.db").string());
  args.insert(args.end(), {"--viewpoints", "42", "--resolution", "64x48", "--workers", "2",
                           "--queue-capacity", "4"});
  ServerProcess server(args, log);
  // A few models to query and delete.
  std::vector<std::string> ids;
  for (int i = 0; i < 3; ++i) {
    const auto reply = server.post("/api/models?name=base" + std::to_string(i),
                                   obj_text(make_box(1, 1 + i, 2, 1)));
    ids.push_back(parse_or_null(reply.body).value("id", ""));
  }
  std::atomic<int> malformed{0}, server_errors{0}, answered{0};
  const auto check = [&](const vp::cli::HttpReply& reply) {
    ++answered;
    if (reply.status >= 500 && reply.status != 503) ++server_errors;
    if (reply.content_type.starts_with("application/json") &&
        parse_or_null(reply.body).is_discarded()) {
      ++malformed;
    }
  };
  run_in_threads(6, [&](std::size_t thread) {
    const int t = static_cast<int>(thread);
    for (int i = 0; i < 12; ++i) {
      const std::string& id = ids[static_cast<std::size_t>(i + t) % ids.size()];
      switch ((i + t) % 6) {
        case 0:
          check(server.post("/api/models?name=t" + std::to_string(t * 100 + i),
                            obj_text(make_torus(1.0, 0.1 + 0.01 * (t * 12 + i), 12, 6))));
          break;
        case 1:
          check(server.post("/api/query?k=3", obj_text(make_cube())));
          break;
        case 2:
          check(server.get("/api/models/" + id + "/similar?k=3"));
          break;
        case 3:
          check(server.get("/api/models"));
          break;
        case 4:
          if (t == 0)
            check(server.del("/api/models/" + id));
          else
            check(server.get("/api/models/" + id + "/views"));
          break;
        default:
          check(server.post("/api/models", "garbage\x01\x02"));
          break;
      }
    }
  });
  EXPECT_EQ(answered.load(), 6 * 12);
  EXPECT_EQ(server_errors.load(), 0);
  EXPECT_EQ(malformed.load(), 0);
  // Every listed model answers: store and index agree after the storm.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const json models = parse_or_null(server.get("/api/models").body);
  ASSERT_TRUE(models.is_array());
  for (const json& m : models) {
    const std::string id = m["id"];
    EXPECT_EQ(server.get("/api/models/" + id).status, 200) << id;
  }
  EXPECT_EQ(server.stop(), 0);
  const std::string text = vp::test::read_bytes(log);
  EXPECT_EQ(text.find("ThreadSanitizer"), std::string::npos) << text.substr(0, 4000);
  EXPECT_EQ(text.find("AddressSanitizer"), std::string::npos) << text.substr(0, 4000);
  EXPECT_EQ(text.find("runtime error"), std::string::npos) << text.substr(0, 4000);
}

}  // namespace
}  // namespace vp::server::test
