#include "ops/access_log.h"

#include <spdlog/spdlog.h>

namespace vp::server {

void log_access(const Request& request, const Response& response,
                std::chrono::duration<double> elapsed) {
  const std::string path = request.target.substr(0, request.target.find('?'));
  spdlog::info("request_id={} method={} path={} status={} duration_ms={:.2f} bytes_in={}",
               request.request_id.empty() ? "-" : request.request_id,
               request.method.empty() ? "-" : request.method, path.empty() ? "-" : path,
               response.status, elapsed.count() * 1000.0, request.body.size());
}

}  // namespace vp::server
