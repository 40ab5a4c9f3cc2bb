#pragma once
// What the services (handlers, jobs, the search) are configured with. Apart from settings.h, which
// adds the socket server's settings and the parsing, so route code never sees the socket layer.
#include <cstddef>
#include <string>

#include "index/model_index.h"
#include "pipeline/ingest.h"
#include "query/similarity_search.h"

namespace vp::server {

struct ServiceSettings {
  std::string database = "./var/viewpoint.db";
  std::string web_root;                ///< client/web of the source tree unless --web-root
  std::string api_key;                 ///< empty: writes are open
  bool protect_reads = false;          ///< with an API key: reads need it too
  std::size_t workers = 1;             ///< ingestion worker threads
  std::size_t queue_capacity = 64;     ///< uploads waiting beyond this: 503 + Retry-After
  SearchBudget search;                 ///< the prefilter: --prefilter K, --prefilter-bounds M
  std::size_t max_results = 1000;      ///< most results a query may ask for (?k=)
  std::size_t max_report_models = 64;  ///< most models in one dissimilarity report
  /// How the in-memory index holds signatures (--index-precision).
  CoefficientPrecision index_precision = CoefficientPrecision::half;
  IngestSettings ingest;
  SimilaritySettings similarity;  ///< how queries (and the signatures stored) compare models
};

}  // namespace vp::server
