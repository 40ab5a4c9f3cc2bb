// Several nodes on PostgreSQL (a throwaway cluster, tests/server/postgres_cluster.h): ingestion
// throughput with 1 and 2 workers (each its own viewpoint-server --role worker --workers 1) and the
// per-worker cost, and the time from a job done through API node A to the model answering on node
// B's /similar. Small settings (162 viewpoints, 160x120) unless --full; tori of 1.6-2 k triangles.
//
// Usage: bench_multi_node [--models N] (default 12) [--full] (the default analysis settings)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <thread>

#include "mesh/procedural.h"
#include "postgres_cluster.h"
#include "server_fixture.h"
#include "server_process.h"

namespace {

using namespace vp::server::test;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

bool full_settings = false;  // --full: the server's default analysis (642 viewpoints, 640x480)

std::vector<std::string> node_args(const std::string& url, const std::string& role) {
  auto args = full_settings ? std::vector<std::string>{"--db", url, "--log-level", "warn"}
                            : small_server_args(url);
  args.insert(args.end(), {"--role", role});
  return args;
}

vp::Mesh mesh(std::size_t i) {
  return vp::make_torus(1.0, 0.2 + 0.01 * static_cast<double>(i), 40 + static_cast<int>(i), 20);
}

std::size_t done_jobs(const ServerProcess& api) {
  const auto jobs = parse_or_null(api.get("/api/jobs?limit=1000"));
  std::size_t done = 0;
  for (const auto& job : jobs) done += job.value("state", "") == "done";
  return done;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t models = 12;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--models") == 0) models = std::stoul(argv[++i]);
  }
  for (int i = 1; i < argc; ++i) full_settings |= std::strcmp(argv[i], "--full") == 0;
  PostgresCluster cluster;
  if (!cluster.unavailable().empty()) {
    std::printf("skipped: PostgreSQL cannot be started: %s\n", cluster.unavailable().c_str());
    return 0;
  }
  const std::string logs = std::filesystem::temp_directory_path().string();
  double one_worker = 0;
  for (const std::size_t workers : {std::size_t{1}, std::size_t{2}}) {
    const std::string url = cluster.create_database("bench_" + std::to_string(workers));
    ServerProcess api(node_args(url, "api"), logs + "/bench_multi_node_api.log");
    std::vector<std::unique_ptr<ServerProcess>> nodes;
    for (std::size_t w = 0; w < workers; ++w) {
      nodes.push_back(std::make_unique<ServerProcess>(node_args(url, "worker"),
                                                      logs + "/bench_multi_node_worker.log"));
    }
    const auto start = Clock::now();
    for (std::size_t i = 0; i < models; ++i) {
      api.post("/api/models?name=t" + std::to_string(i), obj_text(mesh(i)));
    }
    while (done_jobs(api) < models) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const double elapsed = seconds_since(start);
    if (workers == 1) one_worker = elapsed;
    std::printf(
        "ingestion, %zu worker(s): %zu models in %.2f s = %.2f models/s, %.2f s of a worker per "
        "model%s\n",
        workers, models, elapsed, static_cast<double>(models) / elapsed,
        elapsed * static_cast<double>(workers) / static_cast<double>(models),
        workers == 2 ? (", speed-up " + std::to_string(one_worker / elapsed)).c_str() : "");
  }
  // Upload on A, answer on B.
  const std::string url = cluster.create_database("bench_nodes");
  ServerProcess a(node_args(url, "api"), logs + "/bench_multi_node_a.log");
  ServerProcess b(node_args(url, "api"), logs + "/bench_multi_node_b.log");
  ServerProcess worker(node_args(url, "worker"), logs + "/bench_multi_node_worker.log");
  std::vector<double> lags;
  std::vector<double> totals;
  for (std::size_t i = 0; i < 10; ++i) {
    const auto posted = Clock::now();
    const auto accepted = parse_or_null(a.post("/api/models", obj_text(mesh(100 + i))));
    const std::string id = accepted["id"];
    const std::string job = "/api/jobs/" + std::to_string(accepted["job"].get<long>());
    while (parse_or_null(a.get(job)).value("state", "") != "done") {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    const auto done = Clock::now();
    while (b.get("/api/models/" + id + "/similar?k=1").status != 200) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    lags.push_back(seconds_since(done) * 1000);
    totals.push_back(seconds_since(posted) * 1000);
  }
  std::sort(lags.begin(), lags.end());
  std::sort(totals.begin(), totals.end());
  std::printf(
      "upload on A to answer on B: job done on A -> /similar on B p50 %.1f ms, max %.1f ms; "
      "upload -> answer on B p50 %.0f ms (10 uploads)\n",
      lags[lags.size() / 2], lags.back(), totals[totals.size() / 2]);
  return 0;
}
