#pragma once
// Every setting of viewpoint-server, from flags and environment variables (flags win). Limits are
// settings with defaults here, not constants scattered through the code.
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "http/http_server.h"
#include "service_settings.h"

namespace vp::server {

/// What a node does (--role): api nodes answer HTTP and keep the in-memory index, workers ingest
/// (answering only /healthz and /metrics), all does both. Separate roles need a shared store.
enum class ServerRole { all, api, worker };
const char* to_string(ServerRole role);

struct ServerSettings {
  HttpSettings http;
  ServiceSettings service;
  ServerRole role = ServerRole::all;
  std::chrono::seconds lease{30};  ///< a shared store's job lease (--lease-seconds)
  std::string log_level = "info";
};

/// Parses argv (without the program name) over the environment (VIEWPOINT_LISTEN, VIEWPOINT_DB,
/// VIEWPOINT_API_KEY, VIEWPOINT_WEB_ROOT, ...). Throws vp::Error(invalid_argument) on a bad flag.
ServerSettings parse_settings(const std::vector<std::string>& args);

/// The --help text.
std::string settings_usage();

}  // namespace vp::server
