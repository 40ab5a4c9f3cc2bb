#pragma once
// JSON forms of stored records (the shapes schema/openapi.yaml documents).
#include <nlohmann/json.hpp>

#include "store/store.h"

namespace vp::server {

nlohmann::json model_json(const ModelRecord& model);
nlohmann::json job_json(const JobRecord& job);

}  // namespace vp::server
