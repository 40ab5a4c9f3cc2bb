#pragma once
// The access log line of every answered request (spdlog): request id, method, path, status,
// duration. The query string is left out (it may carry names) and so is the Authorization header,
// always.
#include <chrono>

#include "http/message.h"

namespace vp::server {

void log_access(const Request& request, const Response& response,
                std::chrono::duration<double> elapsed);

}  // namespace vp::server
