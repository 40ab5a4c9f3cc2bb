#pragma once
// What handlers work with: the settings, the store, the index, the worker pool, the search and the
// metrics. Built once by main (or by a test on a :memory: database).
#include <functional>

#include "index/model_index.h"
#include "jobs/parsed_uploads.h"
#include "jobs/worker_pool.h"
#include "ops/metrics.h"
#include "query/similarity_search.h"
#include "service_settings.h"
#include "store/store.h"

namespace vp::server {

struct Services {
  const ServiceSettings& settings;
  Store& store;
  ModelIndex& index;
  SimilaritySearch& search;
  Metrics& metrics;
  WorkerPool* workers = nullptr;  ///< null in handler tests that do not ingest
  /// Meshes parsed by the upload route for this process's workers (null: they parse the upload).
  ParsedUploads* parsed_uploads = nullptr;
};

}  // namespace vp::server
