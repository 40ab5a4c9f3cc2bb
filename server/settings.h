#pragma once
// Every setting of viewpoint-server, from flags and environment variables (flags win). Limits are
// settings with defaults here, not constants scattered through the code.
#include <cstdint>
#include <string>
#include <vector>

#include "http/http_server.h"
#include "service_settings.h"

namespace vp::server {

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
