// viewpoint-server: the retrieval server. Opens the store (refusing a database another server
// owns, a foreign file or a damaged one; then applying migrations), rebuilds the index, resumes
// unfinished jobs, serves HTTP until SIGINT/SIGTERM, then stops cleanly: no new requests, running
// handlers finish, workers finish or abandon their job (it resumes at the next start).
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <iostream>
#include <thread>

#include "common/error.h"
#include "common/thread_sanitizer.h"

#include "http/http_server.h"
#include "index/index_follower.h"
#include "index/prepare_index.h"
#include "jobs/ingestion_job.h"
#include "jobs/job_claimer.h"
#include "ops/access_log.h"
#include "routes/responses.h"
#include "routes/router.h"
#include "services.h"
#include "settings.h"
#include "store/open_store.h"

namespace {

using namespace vp::server;

/// The store --db names. A PostgreSQL server that is not up yet (nodes started together) is waited
/// for, up to a minute.
std::unique_ptr<Store> open_store_waiting(const std::string& database) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (true) {
    try {
      return open_store(database);
    } catch (const vp::Error& e) {
      if (e.code() != vp::ErrorCode::unavailable || !is_postgres_url(database) ||
          std::chrono::steady_clock::now() > deadline) {
        throw;
      }
      spdlog::warn("waiting for the database: {}", e.what());
      std::this_thread::sleep_for(std::chrono::seconds(1));
    }
  }
}

bool worker_route(const Request& request) {
  const std::string path = request.target.substr(0, request.target.find('?'));
  return path == "/healthz" || path == "/metrics";
}

int serve(const ServerSettings& settings) {
  const auto opening = std::chrono::steady_clock::now();
  const std::unique_ptr<Store> owned_store = open_store_waiting(settings.service.database);
  Store& store = *owned_store;
  auto* shared = dynamic_cast<PostgresStore*>(owned_store.get());
  const bool serves_api = settings.role != ServerRole::worker;
  const bool ingests = settings.role != ServerRole::api;
  Metrics metrics;
  const vp::Comparer comparer(
      vp::level_for_viewpoint_count(settings.service.ingest.channel.viewpoints),
      settings.service.similarity);
  ModelIndex index(comparer, settings.service.index_precision);
  SimilaritySearch search(comparer, settings.service.search, index);
  // A shared store's changes from here on are followed (read before the load: a model stored
  // meanwhile is applied twice, which changes nothing).
  const std::int64_t followed_from = shared && serves_api ? shared->last_change() : 0;
  // The index filled from the stored signatures (other settings' made again), older models queued
  // for their descriptor record (resumed below with the other pending jobs). Workers keep none.
  const IndexLoad load = serves_api ? prepare_index(store, index, comparer) : IndexLoad{};
  store.start_background_checks();  // after the load: not competing with it for the disk
  const std::size_t reanalyses = load.jobs.size();
  spdlog::info(
      "index: {} models ({} signatures made again, {} left out, {} outdated records queued for "
      "reanalysis) in {:.1f} s, {} MiB of {} signatures and features",
      load.indexed, load.remade, load.left_out, load.outdated,
      std::chrono::duration<double>(std::chrono::steady_clock::now() - opening).count(),
      index.memory_bytes() >> 20, to_string(index.precision()));
  Services services{settings.service, store, index, search, metrics, nullptr};
  // Local store: a pool fed by this process's uploads. Shared store: workers that claim jobs from
  // it, and an index that follows it.
  ParsedUploads parsed_uploads(kParsedUploadsBudget);  // outlives the workers that take from it
  std::unique_ptr<WorkerPool> workers;
  std::unique_ptr<JobClaimer> claimer;
  std::unique_ptr<IndexFollower> follower;
  std::size_t resumed = 0;
  if (!shared) {
    workers = std::make_unique<WorkerPool>(
        settings.service.workers, settings.service.queue_capacity,
        [&services](std::int64_t job, std::chrono::duration<double> waited) {
          run_ingestion_job(job, waited, services,
                            [&services] { return services.workers->stopping(); });
        });
    services.workers = workers.get();
    services.parsed_uploads = &parsed_uploads;
    resumed = resume_unfinished_jobs(services);
  } else {
    if (ingests) {
      claimer =
          std::make_unique<JobClaimer>(services, *shared, settings.service.workers, settings.lease);
    }
    if (serves_api) {
      follower = std::make_unique<IndexFollower>(*shared, index, comparer, followed_from);
    }
  }

  HttpCallbacks callbacks;
  callbacks.handle = [&services, serves_api](const Request& request) {
    if (!serves_api && !worker_route(request)) {
      throw vp::Error(vp::ErrorCode::not_found,
                      "this node only ingests (--role worker): ask an API node");
    }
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
      "viewpoint-server listening on http://{}:{} (role {}, database {}, {} models, {} jobs "
      "resumed, {} of them reanalyses of models stored before the descriptor record)",
      settings.http.host, http.port(), to_string(settings.role),
      redacted_url(settings.service.database), index.size(), resumed, reanalyses);
  // Scripts and tests read the bound port from this line (with --listen HOST:0).
  std::cout << "listening on " << settings.http.host << ":" << http.port() << std::endl;
  http.run_until_signal();
  spdlog::info("stopping: waiting for workers");
  if (workers) workers->stop();
  if (claimer) claimer->stop();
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
