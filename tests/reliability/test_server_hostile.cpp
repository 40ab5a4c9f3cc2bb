// viewpoint-server over real HTTP on loopback under hostile clients: every corpus file uploaded or
// queried is refused and stores nothing, the static handler stays inside its root (symlinks too),
// the API key never reaches the log, the connection cap answers 503 with Retry-After, and SIGKILL
// during ingestion or deletion leaves only whole models behind.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <nlohmann/json.hpp>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>
#include <chrono>
#include <fstream>
#include <map>
#include <thread>

#include "mesh/procedural.h"
#include "reliability/bad_corpus.h"
#include "server_fixture.h"
#include "server_process.h"
#include "support/test_paths.h"

namespace vp::server::test {
namespace {

using nlohmann::json;
namespace asio = boost::asio;

std::string temp_db(const std::string& tag) {
  return (vp::test::temporary_directory(tag) / "viewpoint.db").string();
}

std::size_t model_count(const ServerProcess& server) {
  const json models = parse_or_null(server.get("/api/models"));
  EXPECT_TRUE(models.is_array());
  return models.is_array() ? models.size() : 0;
}

// Rows of every table of the database (read while the server runs: it uses WAL), and the jobs
// that still hold an upload.
std::map<std::string, long> table_rows(const std::string& path) {
  std::map<std::string, long> rows;
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    ADD_FAILURE() << "cannot open " << path;
    sqlite3_close(db);
    return rows;
  }
  const auto scalar = [&](const std::string& sql) {
    sqlite3_stmt* statement = nullptr;
    long value = -1;
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &statement, nullptr) == SQLITE_OK &&
        sqlite3_step(statement) == SQLITE_ROW) {
      value = sqlite3_column_int64(statement, 0);
    }
    sqlite3_finalize(statement);
    return value;
  };
  std::vector<std::string> tables;
  sqlite3_stmt* statement = nullptr;
  sqlite3_prepare_v2(db, "SELECT name FROM sqlite_master WHERE type = 'table'", -1, &statement,
                     nullptr);
  while (sqlite3_step(statement) == SQLITE_ROW) {
    tables.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(statement, 0)));
  }
  sqlite3_finalize(statement);
  for (const auto& table : tables) rows[table] = scalar("SELECT COUNT(*) FROM \"" + table + "\"");
  rows["jobs holding an upload"] = scalar("SELECT COUNT(*) FROM jobs WHERE upload IS NOT NULL");
  rows["jobs not failed"] = scalar("SELECT COUNT(*) FROM jobs WHERE state != 'failed'");
  sqlite3_close(db);
  return rows;
}

// A JSON error body as the API promises: {"error":{"code","message"}}.
bool is_json_error(const vp::cli::HttpReply& reply) {
  const json body = parse_or_null(reply);
  return body.is_object() && body.contains("error") && body["error"]["code"].is_string() &&
         body["error"]["message"].is_string();
}

TEST(ServerHostile, EveryCorpusFileIsRefusedAndStoresNothing) {
  const std::string db = temp_db("hostile-corpus");
  ServerProcess server(small_server_args(db), temp_db("hostile-corpus-log") + ".log");
  const std::string kept = upload_and_wait(server, make_box(1, 2, 3, 1), "kept");
  ASSERT_EQ(model_count(server), 1u);
  auto rows_before = table_rows(db);
  std::size_t refused_at_once = 0, failed_jobs = 0;
  int n = 0;
  for (const auto& e : vp::test::read_bad_corpus()) {
    const std::string bytes = vp::test::read_bytes(e.file);
    const std::string name = "bad-" + std::to_string(n++) + e.file.extension().string();
    // A query parses the mesh at once: a 4xx JSON error.
    const auto query = server.post("/api/query?k=3", bytes);
    EXPECT_TRUE(query.status >= 400 && query.status < 500) << e.shown_name << ": " << query.status;
    EXPECT_TRUE(is_json_error(query)) << e.shown_name << ": " << query.body;
    // An upload is refused at once, or accepted as a job that fails with a reason.
    const auto upload = server.post("/api/models?name=" + name, bytes);
    if (upload.status >= 400 && upload.status < 500) {
      EXPECT_TRUE(is_json_error(upload)) << e.shown_name << ": " << upload.body;
      ++refused_at_once;
      continue;
    }
    ASSERT_EQ(upload.status, 202) << e.shown_name << ": " << upload.body;
    const json state = wait_for_job(server, parse_or_null(upload)["job"]);
    EXPECT_EQ(state["state"], "failed") << e.shown_name << ": " << state.dump();
    ++failed_jobs;
  }
  std::printf("corpus uploads: %zu refused with 4xx, %zu accepted then failed\n", refused_at_once,
              failed_jobs);
  // The database unchanged but for one failed job per upload that got that far, each without its
  // bytes.
  auto rows_after = table_rows(db);
  EXPECT_EQ(rows_after["jobs"], rows_before["jobs"] + static_cast<long>(failed_jobs));
  EXPECT_EQ(rows_after["jobs not failed"], rows_before["jobs not failed"]);
  EXPECT_EQ(rows_after["jobs holding an upload"], 0);
  rows_after["jobs"] = rows_before["jobs"];
  EXPECT_EQ(rows_after, rows_before);
  // Still serving, the kept model whole and answering queries.
  EXPECT_EQ(server.get("/healthz").status, 200);
  EXPECT_EQ(model_count(server), 1u);
  EXPECT_EQ(server.get("/api/models/" + kept).status, 200);
  EXPECT_EQ(server.get("/api/models/" + kept + "/similar?k=3").status, 200);
}

TEST(ServerHostile, StaticFilesStayInsideTheWebRoot) {
  const auto dir = vp::test::temporary_directory("hostile-web");
  std::filesystem::create_directories(dir / "web");
  std::ofstream(dir / "web" / "index.html") << "<!doctype html><title>viewpoint</title>";
  std::ofstream(dir / "secret.txt") << "secret-outside-the-root";
  std::filesystem::create_symlink(dir / "secret.txt", dir / "web" / "leak.txt");
  std::filesystem::create_directory_symlink(dir, dir / "web" / "up");
  auto args = small_server_args(temp_db("hostile-web-db"));
  args.insert(args.end(), {"--web-root", (dir / "web").string()});
  ServerProcess server(args, temp_db("hostile-web-log") + ".log");
  EXPECT_EQ(server.get("/").status, 200);
  for (const std::string target :
       {"/../secret.txt", "/%2e%2e/secret.txt", "/%2E%2E%2Fsecret.txt", "/..%2fsecret.txt",
        "/leak.txt", "/up/secret.txt", "/./../secret.txt", "/%252e%252e/secret.txt", "//etc/passwd",
        "/%00index.html"}) {
    const std::string answer = raw_exchange(
        server.port(), "GET " + target + " HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
    EXPECT_EQ(answer.find("secret-outside-the-root"), std::string::npos) << target;
    EXPECT_FALSE(answer.starts_with("HTTP/1.1 200")) << target << ": " << answer.substr(0, 80);
  }
  EXPECT_EQ(server.get("/healthz").status, 200);
}

TEST(ServerHostile, ApiKeyNeverReachesTheLog) {
  const std::string key = "s3cret-key-0123456789";
  const std::string log = temp_db("hostile-key-log") + ".log";
  {
    auto args = small_server_args(temp_db("hostile-key"));
    args.insert(args.end(), {"--api-key", key, "--log-level", "debug"});
    ServerProcess server(args, log);
    EXPECT_EQ(server.post("/api/models?name=a", obj_text(make_cube())).status, 401);
    EXPECT_EQ(server.post("/api/models?name=a", obj_text(make_cube()), key + "x").status, 401);
    EXPECT_EQ(server.del("/api/models/0123456789abcdef").status, 401);
    const auto accepted = server.post("/api/models?name=a", obj_text(make_cube()), key);
    EXPECT_TRUE(accepted.status == 202 || accepted.status == 200) << accepted.body;
    EXPECT_EQ(server.get("/api/models").status, 200);  // reads stay open by default
    // The key in a query string or a header name must not be echoed either.
    server.get("/api/models?api_key=" + key);
    EXPECT_EQ(server.stop(), 0);
  }
  const std::string text = vp::test::read_bytes(log);
  EXPECT_FALSE(text.empty());
  EXPECT_EQ(text.find(key), std::string::npos) << "the API key appears in the log";
}

TEST(ServerHostile, ConnectionCapAnswers503WithRetryAfter) {
  auto args = small_server_args(temp_db("hostile-cap"));
  args.insert(args.end(), {"--max-connections", "2", "--idle-timeout", "10"});
  ServerProcess server(args, temp_db("hostile-cap-log") + ".log");
  asio::io_context io;
  std::vector<asio::ip::tcp::socket> held;
  for (int i = 0; i < 2; ++i) {
    held.emplace_back(io);
    held.back().connect({asio::ip::make_address("127.0.0.1"), server.port()});
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const std::string answer =
      raw_exchange(server.port(), "GET /healthz HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
  EXPECT_TRUE(answer.starts_with("HTTP/1.1 503")) << answer.substr(0, 120);
  EXPECT_NE(answer.find("Retry-After"), std::string::npos) << answer.substr(0, 300);
  held.clear();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(server.get("/healthz").status, 200);
}

TEST(ServerHostile, FullIngestionQueueAnswers503WithRetryAfter) {
  auto args = small_server_args(temp_db("hostile-queue"));
  args.insert(args.end(), {"--queue-capacity", "1", "--workers", "1", "--viewpoints", "642",
                           "--resolution", "320x240"});
  ServerProcess server(args, temp_db("hostile-queue-log") + ".log");
  std::vector<long> jobs;
  int refused = 0;
  for (int i = 0; i < 6; ++i) {
    const auto reply = server.post("/api/models?name=q" + std::to_string(i),
                                   obj_text(make_torus(1.0, 0.1 + 0.05 * i, 32, 16)));
    if (reply.status == 503 || reply.status == 429) {
      ++refused;
      EXPECT_TRUE(reply.headers.count("retry-after")) << reply.status;
      EXPECT_TRUE(is_json_error(reply)) << reply.body;
    } else {
      ASSERT_EQ(reply.status, 202) << reply.body;
      jobs.push_back(parse_or_null(reply)["job"]);
    }
  }
  EXPECT_GT(refused, 0) << "six uploads at once never filled a queue of one";
  // What was accepted still completes.
  for (const long job : jobs) EXPECT_EQ(wait_for_job(server, job)["state"], "done") << job;
  EXPECT_EQ(model_count(server), jobs.size());
}

TEST(ServerHostile, TricklingClientIsCutOffByTheRequestTimeout) {
  auto args = small_server_args(temp_db("hostile-slow"));
  args.insert(args.end(), {"--request-timeout", "2", "--idle-timeout", "2"});
  ServerProcess server(args, temp_db("hostile-slow-log") + ".log");
  asio::io_context io;
  asio::ip::tcp::socket socket(io);
  socket.connect({asio::ip::make_address("127.0.0.1"), server.port()});
  const std::string request =
      "POST /api/models HTTP/1.1\r\nHost: x\r\nX-Pad: " + std::string(400, 'a') + "\r\n\r\n";
  const auto started = std::chrono::steady_clock::now();
  double cut_after = -1;
  // One byte every 200 ms would take 80 s for the whole header.
  for (const char c : request) {
    boost::system::error_code ec;
    asio::write(socket, asio::buffer(&c, 1), ec);
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (ec) {
      cut_after = elapsed;
      break;
    }
    if (elapsed > 15) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  EXPECT_GT(cut_after, 0) << "the trickling client was never cut off";
  EXPECT_LT(cut_after, 8.0);
  EXPECT_EQ(server.get("/healthz").status, 200);
}

// Every model listed is whole: its record, descriptor and views answer, and so does a query.
void expect_only_whole_models(const ServerProcess& server) {
  const json models = parse_or_null(server.get("/api/models"));
  ASSERT_TRUE(models.is_array());
  for (const json& m : models) {
    const std::string id = m["id"];
    EXPECT_EQ(server.get("/api/models/" + id).status, 200) << id;
    EXPECT_EQ(server.get("/api/models/" + id + "/descriptor").status, 200) << id;
    EXPECT_EQ(server.get("/api/models/" + id + "/views").status, 200) << id;
    EXPECT_EQ(server.get("/api/models/" + id + "/similar?k=2").status, 200) << id;
  }
}

TEST(ServerHostile, KilledDuringIngestionAndDeletionLeavesOnlyWholeModels) {
  const std::string db = temp_db("hostile-kill");
  const std::string log = db + ".log";
  std::string first;
  {
    ServerProcess server(small_server_args(db), log);
    first = upload_and_wait(server, make_box(1, 1, 2, 1), "first");
  }
  int killed_mid_ingestion = 0;
  for (int round = 0; round < 3; ++round) {
    long job = 0;
    std::string victim;
    {
      // SIGKILL while a new model is being ingested (a finer analysis, so it is still running).
      auto args = small_server_args(db);
      args.insert(args.end(), {"--viewpoints", "642", "--resolution", "320x240"});
      ServerProcess server(args, log);
      const json accepted =
          parse_or_null(server.post("/api/models?name=round" + std::to_string(round),
                                    obj_text(make_torus(1.0, 0.2 + 0.1 * round, 48, 24))));
      job = accepted.value("job", 0L);
      std::this_thread::sleep_for(std::chrono::milliseconds(100 + 150 * round));
      const json state = parse_or_null(server.get("/api/jobs/" + std::to_string(job)));
      if (state.is_object() && state["state"] != "done") ++killed_mid_ingestion;
      server.kill();
    }
    {
      // After restart the pending job completes; then SIGKILL in the middle of its deletion.
      ServerProcess server(small_server_args(db), log);
      expect_only_whole_models(server);
      if (job != 0) {
        const json state = wait_for_job(server, job);
        EXPECT_EQ(state["state"], "done") << state.dump();
        victim = state.value("model", "");
      }
      EXPECT_EQ(server.get("/api/models/" + first).status, 200);
      const json models = parse_or_null(server.get("/api/models"));
      for (const json& m : models) {
        if (m["id"] != first) victim = m["id"];
      }
      if (!victim.empty()) {
        std::thread deleter([&] {
          try {
            server.del("/api/models/" + victim);
          } catch (const std::exception&) {
            // The kill may cut the answer off: that is the point.
          }
        });
        std::this_thread::sleep_for(std::chrono::milliseconds(2 * round));
        server.kill();
        deleter.join();
      }
    }
    ServerProcess server(small_server_args(db), log);
    expect_only_whole_models(server);
    EXPECT_EQ(server.get("/api/models/" + first + "/descriptor").status, 200);
    if (!victim.empty()) {
      // Deleted or kept, but whole either way.
      const int status = server.get("/api/models/" + victim).status;
      EXPECT_TRUE(status == 200 || status == 404) << status;
      if (status == 404) {
        EXPECT_EQ(server.get("/api/models/" + victim + "/descriptor").status, 404);
      }
    }
  }
  EXPECT_GT(killed_mid_ingestion, 0) << "no kill landed during an ingestion";
}

}  // namespace
}  // namespace vp::server::test
