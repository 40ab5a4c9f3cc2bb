// viewpoint-server: the retrieval server. Opens the store (refusing a database another server
// owns, a foreign file or a damaged one; then applying migrations), rebuilds the index, resumes
// unfinished jobs, serves HTTP until SIGINT/SIGTERM, then stops cleanly: no new requests, running
// handlers finish, workers finish or abandon their job (it resumes at the next start).
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <iostream>

#include "common/error.h"
#include "common/thread_sanitizer.h"

#include "http/http_server.h"
#include "index/prepare_index.h"
#include "jobs/ingestion_job.h"
#include "ops/access_log.h"
#include "routes/responses.h"
#include "routes/router.h"
#include "services.h"
#include "settings.h"

namespace {

using namespace vp::server;

int serve(const ServerSettings& settings) {
  const auto opening = std::chrono::steady_clock::now();
  Store store(settings.service.database);
  Metrics metrics;
  const vp::Comparer comparer(
      vp::level_for_viewpoint_count(settings.service.ingest.channel.viewpoints),
      settings.service.similarity);
  ModelIndex index(comparer, settings.service.index_precision);
  SimilaritySearch search(comparer, settings.service.search, index);
  // The index filled from the stored signatures (other settings' made again), older models queued
  // for their descriptor record (resumed below with the other pending jobs).
  const IndexLoad load = prepare_index(store, index, comparer);
  const std::size_t reanalyses = load.jobs.size();
  spdlog::info(
      "index: {} models ({} signatures made again, {} left out) in {:.1f} s, {} MiB of {} "
      "signatures and features",
      load.indexed, load.remade, load.left_out,
      std::chrono::duration<double>(std::chrono::steady_clock::now() - opening).count(),
      index.memory_bytes() >> 20, to_string(index.precision()));
  Services services{settings.service, store, index, search, metrics, nullptr};
  WorkerPool workers(settings.service.workers, settings.service.queue_capacity,
                     [&services](std::int64_t job, std::chrono::duration<double> waited) {
                       run_ingestion_job(job, waited, services,
                                         [&services] { return services.workers->stopping(); });
                     });
  services.workers = &workers;
  const std::size_t resumed = resume_unfinished_jobs(services);

  HttpCallbacks callbacks;
  callbacks.handle = [&services](const Request& request) {
    return handle_request(request, services);
  };
  callbacks.admit = [&services](const Request& request) {
    return admit_request(request, services);
  };
  callbacks.error_response = [](const vp::Error& error) { return error_response(error); };
  callbacks.observe = [&metrics](const Request& request, const Response& response,
                                 std::chrono::duration<double> elapsed) {
    metrics.observe_request(response.route, response.status, elapsed.count());
    log_access(request, response, elapsed);
  };
  HttpServer http(settings.http, std::move(callbacks));
  http.start();
  spdlog::info(
      "viewpoint-server listening on http://{}:{} (database {}, {} models, {} jobs resumed, {} of "
      "them reanalyses of models stored before the descriptor record)",
      settings.http.host, http.port(), settings.service.database, index.size(), resumed,
      reanalyses);
  // Scripts and tests read the bound port from this line (with --listen HOST:0).
  std::cout << "listening on " << settings.http.host << ":" << http.port() << std::endl;
  http.run_until_signal();
  spdlog::info("stopping: waiting for workers");
  workers.stop();
  spdlog::info("stopped");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  vp::serialize_tbb_under_thread_sanitizer();
  const std::vector<std::string> args(argv + 1, argv + argc);
  for (const auto& arg : args) {
    if (arg == "--help" || arg == "-h") {
      std::cout << settings_usage();
      return 0;
    }
    if (arg == "--version") {
      std::cout << "viewpoint-server " << VP_VERSION << "\n";
      return 0;
    }
  }
  ServerSettings settings;
  try {
    settings = parse_settings(args);
  } catch (const vp::Error& e) {
    std::cerr << "viewpoint-server: " << e.what() << "\n" << settings_usage();
    return 2;
  }
  auto logger = spdlog::stderr_color_mt("viewpoint");
  spdlog::set_default_logger(logger);
  spdlog::set_level(spdlog::level::from_str(settings.log_level));
  try {
    return serve(settings);
  } catch (const vp::Error& e) {
    spdlog::critical("{}", e.what());
    return 1;
  } catch (const std::exception& e) {
    spdlog::critical("{}", e.what());
    return 1;
  }
}
