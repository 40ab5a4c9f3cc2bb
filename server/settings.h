#pragma once
// Every setting of viewpoint-server, from flags and environment variables (flags win). Limits are
// settings with defaults here, not constants scattered through the code.
#include <cstdint>
#include <string>
#include <vector>

#include "http/http_server.h"
#include "pipeline/ingest.h"

namespace vp::server {

struct ServiceSettings {
  std::string database = "./var/viewpoint.db";
  std::string web_root;                   ///< client/web of the source tree unless --web-root
  std::string api_key;                    ///< empty: writes are open
  bool protect_reads = false;             ///< with an API key: reads need it too
  std::size_t workers = 1;                ///< ingestion worker threads
  std::size_t queue_capacity = 64;        ///< uploads waiting beyond this: 503 + Retry-After
  std::size_t prefilter_candidates = 20;  ///< K nearest by features, then registered exactly
  std::size_t max_results = 1000;         ///< most results a query may ask for (?k=)
  std::size_t max_report_models = 64;     ///< most models in one dissimilarity report
  IngestSettings ingest;
  SimilaritySettings similarity;  ///< how queries (and the signatures stored) compare models
};

struct ServerSettings {
  HttpSettings http;
  ServiceSettings service;
  std::string log_level = "info";
};

/// Parses argv (without the program name) over the environment (VIEWPOINT_LISTEN, VIEWPOINT_DB,
/// VIEWPOINT_API_KEY, VIEWPOINT_WEB_ROOT, ...). Throws vp::Error(invalid_argument) on a bad flag.
ServerSettings parse_settings(const std::vector<std::string>& args);

/// The --help text.
std::string settings_usage();

}  // namespace vp::server
