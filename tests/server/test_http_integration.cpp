// viewpoint-server over real HTTP on loopback, on an ephemeral port and a temporary database.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <nlohmann/json.hpp>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include "mesh/procedural.h"
#include "server_fixture.h"
#include "server_process.h"
#include "support/test_paths.h"

namespace vp::server::test {
namespace {

using nlohmann::json;
namespace asio = boost::asio;

json parse(const vp::cli::HttpReply& reply) {
  return json::parse(reply.body);
}

std::string upload(const ServerProcess& server, const std::string& obj, const std::string& name) {
  const auto reply = server.post("/api/models?name=" + name, obj);
  EXPECT_TRUE(reply.status == 202 || reply.status == 200) << reply.body;
  const json accepted = parse(reply);
  if (!accepted["job"].is_null()) {
    EXPECT_EQ(wait_for_job(server, accepted["job"])["state"], "done");
  }
  return accepted["id"];
}

std::string temp_db(const std::string& tag) {
  return (vp::test::temporary_directory(tag) / "viewpoint.db").string();
}

TEST(HttpIntegration, UploadQueryDeleteAndRestartKeepsEverything) {
  const std::string db = temp_db("http-restart");
  const std::string log = db + ".log";
  std::string torus_id, cube_id;
  json similar_before;
  {
    ServerProcess server(small_server_args(db), log);
    EXPECT_EQ(parse(server.get("/healthz"))["status"], "ok");
    torus_id = upload(server, obj_text(make_torus(1.0, 0.35, 24, 12)), "torus");
    cube_id = upload(server, obj_text(make_cube()), "cube");
    similar_before = parse(server.get("/api/models/" + torus_id + "/similar?k=10"));
    ASSERT_EQ(similar_before.size(), 2u);
    EXPECT_EQ(similar_before[0]["id"], torus_id);  // its own nearest neighbour
    EXPECT_EQ(similar_before[0]["d"], 0.0);
    EXPECT_EQ(server.stop(), 0);
  }
  {
    ServerProcess server(small_server_args(db), log);
    EXPECT_EQ(parse(server.get("/api/models")).size(), 2u);
    EXPECT_EQ(parse(server.get("/api/models/" + torus_id + "/similar?k=10")), similar_before);
    EXPECT_EQ(server.get("/api/models/" + cube_id + "/thumbnail.png").status, 200);
    // PATCH crosses the wire like the other methods; the new axis survives the restarts below.
    const auto patched = server.patch("/api/models/" + torus_id, R"({"up":"-Z"})");
    EXPECT_EQ(patched.status, 200) << patched.body;
    EXPECT_EQ(parse(patched)["up"], "-Z");
    EXPECT_EQ(server.del("/api/models/" + cube_id).status, 200);
    EXPECT_EQ(server.get("/api/models/" + cube_id).status, 404);
    EXPECT_EQ(parse(server.get("/api/models/" + torus_id + "/similar?k=10")).size(), 1u);
    EXPECT_EQ(server.stop(), 0);
  }
  ServerProcess server(small_server_args(db), log);
  EXPECT_EQ(server.get("/api/models/" + cube_id).status, 404);
  EXPECT_EQ(parse(server.get("/api/models/" + torus_id))["up"], "-Z");
  EXPECT_EQ(parse(server.get("/healthz"))["index_size"], 1);
}

TEST(HttpIntegration, ConcurrentUploadsAllLand) {
  auto args = small_server_args(temp_db("http-concurrent"));
  args.insert(args.end(), {"--workers", "2"});
  ServerProcess server(args, temp_db("http-concurrent-log") + ".log");
  const std::vector<Mesh> meshes = {
      make_cube(),       make_torus(1.0, 0.3, 16, 8), make_cylinder(0.5, 2, 16),
      make_icosphere(1), make_box(1, 0.5, 0.2, 1),    make_cup(1, 1, 0.1, 16)};
  std::vector<std::string> ids(meshes.size());
  run_in_threads(meshes.size(), [&](std::size_t i) {
    std::string name = "m";  // (not "m" + ...: GCC 12 misreports -Wrestrict there)
    name += std::to_string(i);
    ids[i] = upload(server, obj_text(meshes[i]), name);
  });
  EXPECT_EQ(parse(server.get("/api/models")).size(), meshes.size());
  for (const std::string& id : ids) {
    EXPECT_EQ(parse(server.get("/api/models/" + id + "/similar?k=1"))[0]["id"], id);
  }
  // The same file uploaded concurrently many times is stored once.
  run_in_threads(4, [&](std::size_t) { upload(server, obj_text(meshes[0]), "dup"); });
  EXPECT_EQ(parse(server.get("/api/models")).size(), meshes.size());
}

TEST(HttpIntegration, ErrorPathsOverTheWire) {
  auto args = small_server_args(temp_db("http-errors"));
  args.insert(args.end(),
              {"--max-body-bytes", "100000", "--api-key", "k3y", "--max-header-bytes", "2048"});
  ServerProcess server(args, temp_db("http-errors-log") + ".log");
  // 413 as soon as the headers announce too much: the body is never sent.
  const std::string too_large =
      raw_exchange(server.port(),
                   "POST /api/models HTTP/1.1\r\nHost: x\r\nAuthorization: Bearer k3y\r\n"
                   "Content-Length: 999999999\r\n\r\n");
  EXPECT_TRUE(too_large.starts_with("HTTP/1.1 413")) << too_large;
  EXPECT_NE(too_large.find("\"too_large\""), std::string::npos);
  const std::string malformed = raw_exchange(server.port(), "NONSENSE\r\n\r\n");
  EXPECT_TRUE(malformed.starts_with("HTTP/1.1 400")) << malformed;
  const std::string huge_header = raw_exchange(
      server.port(), "GET /healthz HTTP/1.1\r\nX-Big: " + std::string(4096, 'a') + "\r\n\r\n");
  EXPECT_TRUE(huge_header.starts_with("HTTP/1.1 431")) << huge_header;
  EXPECT_EQ(server.post("/api/models", obj_text(make_cube())).status, 401);
  EXPECT_EQ(server.post("/api/models", obj_text(make_cube()), "wrong").status, 401);
  EXPECT_EQ(server.post("/api/models", "garbage\x01", "k3y").status, 415);
  EXPECT_EQ(server.post("/api/models", std::string(200000, 'v'), "k3y").status, 413);
  EXPECT_EQ(server.get("/api/models/0123456789abcdef").status, 404);
  const auto unknown = server.get("/api/unknown");
  EXPECT_EQ(unknown.status, 404);
  EXPECT_EQ(parse(unknown)["error"]["code"], "not_found");
  EXPECT_EQ(server.get("/api/models/x/similar?k=-1").status, 404);
  // Still serving after all of it, with nothing stored.
  EXPECT_EQ(parse(server.get("/healthz"))["models"], 0);
  const auto metrics = server.get("/metrics");
  EXPECT_NE(metrics.body.find("status=\"413\""), std::string::npos);
  EXPECT_NE(metrics.body.find("status=\"401\""), std::string::npos);
}

TEST(HttpIntegration, IdleConnectionsAreClosed) {
  auto args = small_server_args(temp_db("http-idle"));
  args.insert(args.end(), {"--idle-timeout", "1", "--request-timeout", "1"});
  ServerProcess server(args, temp_db("http-idle-log") + ".log");
  const auto started = std::chrono::steady_clock::now();
  // A client that sends half a request and stalls is cut off by the timeout.
  const std::string answer = raw_exchange(server.port(), "GET /healthz HTTP/1.1\r\nHost:");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_TRUE(answer.empty()) << answer;
  EXPECT_LT(seconds, 5.0);
  EXPECT_EQ(server.get("/healthz").status, 200);
}

TEST(HttpIntegration, StopDuringIngestionResumesTheJob) {
  const std::string db = temp_db("http-resume");
  const std::string log = db + ".log";
  long job = 0;
  std::string id;
  {
    // A finer analysis so the job is still running when the stop arrives.
    auto args = small_server_args(db);
    args.insert(args.end(), {"--viewpoints", "642", "--resolution", "320x240"});
    ServerProcess server(args, log);
    const json accepted = parse(server.post("/api/models?name=ball", obj_text(make_icosphere(3))));
    job = accepted["job"];
    id = accepted["id"];
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    EXPECT_EQ(server.stop(), 0);
  }
  ServerProcess server(small_server_args(db), log);
  const json state = wait_for_job(server, job);
  EXPECT_EQ(state["state"], "done") << state.dump();
  EXPECT_EQ(server.get("/api/models/" + id).status, 200);
}

TEST(HttpIntegration, ServesTheWebClient) {
  const auto root = vp::test::temporary_directory("http-web");
  std::ofstream(root / "index.html") << "<!doctype html><title>viewpoint</title>";
  auto args = small_server_args(temp_db("http-web-db"));
  args.insert(args.end(), {"--web-root", root.string()});
  ServerProcess server(args, temp_db("http-web-log") + ".log");
  const auto home = server.get("/");
  EXPECT_EQ(home.status, 200);
  EXPECT_TRUE(home.content_type.starts_with("text/html"));
  EXPECT_NE(home.body.find("viewpoint"), std::string::npos);
  EXPECT_EQ(server.get("/../../etc/passwd").status, 404);
  EXPECT_EQ(server.get("/%2e%2e/%2e%2e/etc/passwd").status, 404);
}

TEST(HttpIntegration, CommandLineUploadAndQuery) {
  ServerProcess server(small_server_args(temp_db("http-cli")), temp_db("http-cli-log") + ".log");
  const auto dir = vp::test::temporary_directory("http-cli-files");
  std::ofstream(dir / "torus.obj") << obj_text(make_torus(1.0, 0.35, 24, 12));
  const std::string cli = (vp::test::binary_dir() / "bin" / "viewpoint").string();
  const std::string url = "http://127.0.0.1:" + std::to_string(server.port());
  const std::string out = (dir / "out.json").string();
  ASSERT_EQ(std::system((cli + " upload " + (dir / "torus.obj").string() + " --server " + url +
                         " --json > " + out)
                            .c_str()),
            0);
  std::ifstream uploaded(out);
  const json result = json::parse(uploaded);
  ASSERT_EQ(result.size(), 1u);
  EXPECT_EQ(result[0]["state"], "done");
  const std::string query_out = (dir / "query.json").string();
  ASSERT_EQ(std::system((cli + " query " + (dir / "torus.obj").string() + " --server " + url +
                         " --json > " + query_out)
                            .c_str()),
            0);
  std::ifstream queried(query_out);
  EXPECT_EQ(json::parse(queried)[0]["id"], result[0]["id"]);
  // A bad server address or a missing model is a one-line failure, exit 1.
  EXPECT_NE(
      std::system((cli + " query --id 0000000000000000 --server " + url + " 2>/dev/null").c_str()),
      0);
}

/// %XX for every byte outside the unreserved set.
std::string url_encoded(const std::string& text) {
  std::string out;
  for (const unsigned char c : text) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      char escaped[4];
      std::snprintf(escaped, sizeof escaped, "%%%02X", c);
      out += escaped;
    }
  }
  return out;
}

/// The cells of one CSV line (RFC 4180 quoting).
std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      cells.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  return cells;
}

TEST(HttpIntegration, CsvReportsKeepFormulaLikeNamesAsText) {
  ServerProcess server(small_server_args(temp_db("http-csv")), temp_db("http-csv-log") + ".log");
  const std::vector<std::string> names = {"=HYPERLINK(\"http://example.com\",\"x\")", "@SUM(1+1)",
                                          "+1+2", "-3", "plain"};
  std::vector<std::string> ids;
  for (std::size_t i = 0; i < names.size(); ++i) {
    ids.push_back(
        upload(server, obj_text(make_torus(1.0, 0.2 + 0.05 * i, 16, 8)), url_encoded(names[i])));
  }
  // Repeated ids count once.
  std::string list = ids[0];
  for (int repeat = 0; repeat < 50; ++repeat) {
    for (const std::string& id : ids) list += "," + id;
  }
  const auto report = server.get("/api/reports/dissimilarity?format=csv&ids=" + list);
  ASSERT_EQ(report.status, 200) << report.body;
  std::istringstream lines(report.body);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(lines, line);) rows.push_back(csv_cells(line));
  ASSERT_EQ(rows.size(), names.size() + 1);
  std::vector<std::string> row_names;
  for (std::size_t i = 1; i < rows.size(); ++i) row_names.push_back(rows[i][0]);
  const std::vector<std::string> header_names(rows[0].begin() + 1, rows[0].end());
  EXPECT_EQ(header_names, row_names);
  for (const std::string& cell : row_names) {
    ASSERT_FALSE(cell.empty());
    EXPECT_EQ(std::string("=+-@\t\r").find(cell[0]), std::string::npos)
        << "a spreadsheet would run " << cell;
  }
  // The names are all there, the formula-like ones behind a quote.
  for (const std::string& name : names) {
    const bool formula = std::string("=+-@").find(name[0]) != std::string::npos;
    EXPECT_NE(std::find(row_names.begin(), row_names.end(), formula ? "'" + name : name),
              row_names.end())
        << name;
  }
}

TEST(HttpIntegration, MetricsPassPromtool) {
  ServerProcess server(small_server_args(temp_db("http-metrics")),
                       temp_db("http-metrics-log") + ".log");
  upload(server, obj_text(make_cube()), "cube");
  EXPECT_EQ(server.get("/api/models/0123456789abcdef").status, 404);
  EXPECT_EQ(server.post("/api/models", "garbage\x01").status, 415);
  const auto metrics = server.get("/metrics");
  ASSERT_EQ(metrics.status, 200);
  for (const char* series :
       {"viewpoint_store_errors_total{kind=\"corrupt\"} 0",
        "viewpoint_ingestion_stage_duration_seconds_count{stage=\"analysis\"} 1",
        "viewpoint_ingestion_stage_duration_seconds_count{stage=\"queue\"} 1",
        "viewpoint_ingestion_stage_duration_seconds_count{stage=\"store\"} 1"}) {
    EXPECT_NE(metrics.body.find(series), std::string::npos) << series << "\n" << metrics.body;
  }
  const auto dir = vp::test::temporary_directory("http-metrics-files");
  std::ofstream(dir / "metrics.txt") << metrics.body;
  // promtool (Debian's prometheus package, .ci/packages.txt) checks the format and lints names.
  const std::string command = "promtool check metrics < " + (dir / "metrics.txt").string() + " > " +
                              (dir / "promtool.txt").string() + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream report(dir / "promtool.txt");
  const std::string output(std::istreambuf_iterator<char>(report), {});
  ASSERT_NE(WEXITSTATUS(status), 127) << "promtool not installed (package prometheus)";
  EXPECT_EQ(status, 0) << output;
  EXPECT_EQ(output, "") << output;
}

}  // namespace
}  // namespace vp::server::test
