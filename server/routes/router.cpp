#include "routes/router.h"

#include <spdlog/spdlog.h>

#include "routes/handlers.h"
#include "routes/responses.h"

namespace vp::server {
namespace {

constexpr Route kRoutes[] = {
    {"GET", "/healthz", Access::open, health},
    {"GET", "/metrics", Access::open, metrics},
    {"POST", "/api/models", Access::write, upload_model},
    {"GET", "/api/models", Access::read, list_models},
    {"GET", "/api/models/{id}", Access::read, get_model},
    {"PATCH", "/api/models/{id}", Access::write, update_model},
    {"DELETE", "/api/models/{id}", Access::write, delete_model},
    {"GET", "/api/models/{id}/descriptor", Access::read, get_descriptor},
    {"GET", "/api/models/{id}/views", Access::read, get_views},
    {"GET", "/api/models/{id}/thumbnail.png", Access::read, get_thumbnail},
    {"GET", "/api/models/{id}/saliency", Access::read, get_saliency},
    {"GET", "/api/models/{id}/ao", Access::read, get_ao},
    {"GET", "/api/models/{id}/mesh", Access::read, get_mesh},
    {"GET", "/api/models/{id}/geometry", Access::read, get_geometry},
    {"GET", "/api/models/{id}/similar", Access::read, similar_models},
    {"GET", "/api/jobs", Access::read, list_jobs},
    {"GET", "/api/models/{id}/compare/{other}", Access::read, compare_models},
    {"GET", "/api/jobs/{id}", Access::read, get_job},
    {"POST", "/api/query", Access::read, query_by_mesh},
    {"GET", "/api/reports/dissimilarity", Access::read, dissimilarity_report},
};

std::vector<std::string> pattern_segments(const char* pattern) {
  return parse_target(pattern).segments;
}

/// Placeholder values if the decoded segments match the pattern.
std::optional<std::vector<std::string>> match(const Route& route,
                                              const std::vector<std::string>& segments) {
  const auto pattern = pattern_segments(route.pattern);
  if (pattern.size() != segments.size()) return std::nullopt;
  std::vector<std::string> parameters;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i].starts_with('{')) {
      parameters.push_back(segments[i]);
    } else if (pattern[i] != segments[i]) {
      return std::nullopt;
    }
  }
  return parameters;
}

/// Compares in time that depends only on the lengths, so the key cannot be guessed byte by byte.
bool constant_time_equal(const std::string& a, const std::string& b) {
  unsigned char difference = a.size() == b.size() ? 0 : 1;
  for (std::size_t i = 0; i < a.size(); ++i) {
    difference |= static_cast<unsigned char>(a[i] ^ (b.empty() ? 0 : b[i % b.size()]));
  }
  return difference == 0;
}

bool authorized(const Request& request, const ServiceSettings& settings, Access access) {
  if (settings.api_key.empty() || access == Access::open) return true;
  if (access == Access::read && !settings.protect_reads) return true;
  const auto header = request.header("authorization");
  const std::string prefix = "Bearer ";
  if (!header || !header->starts_with(prefix)) return false;
  return constant_time_equal(header->substr(prefix.size()), settings.api_key);
}

/// Runs `answer`, turning every exception into its JSON error response.
template <typename Answer>
Response guarded(const Request& request, Answer&& answer) {
  try {
    return answer();
  } catch (const HttpError& e) {
    Response response = error_response(e.status(), e.code(), e.what());
    if (e.status() == 503 || e.status() == 429) response.headers.emplace_back("Retry-After", "5");
    return response;
  } catch (const Error& e) {
    if (e.code() == ErrorCode::internal) {
      spdlog::error("request {} {} {}: {}", request.request_id, request.method, request.target,
                    e.what());
    }
    Response response = error_response(e);
    if (e.code() == ErrorCode::unavailable) response.headers.emplace_back("Retry-After", "5");
    return response;
  } catch (const std::exception& e) {
    spdlog::error("request {} {} {}: {}", request.request_id, request.method, request.target,
                  e.what());
    return error_response(500, "internal", "internal error");
  }
}

Response dispatch(const Request& request, Services& services) {
  const Target target = parse_target(request.target);
  const bool is_api = !target.segments.empty() && target.segments[0] == "api";
  bool path_known = false;
  std::string allowed;
  for (const Route& route : kRoutes) {
    auto parameters = match(route, target.segments);
    if (!parameters) continue;
    path_known = true;
    const bool head_of_get = request.method == "HEAD" && std::string(route.method) == "GET";
    if (request.method != route.method && !head_of_get) {
      allowed += allowed.empty() ? route.method : std::string(", ") + route.method;
      continue;
    }
    Response response;
    if (!authorized(request, services.settings, route.access)) {
      response = error_response(401, "unauthorized", "missing or wrong API key");
      response.headers.emplace_back("WWW-Authenticate", "Bearer");
    } else {
      response = guarded(request, [&] {
        return route.handler(RouteCall{request, target, std::move(*parameters)}, services);
      });
    }
    response.route = route.pattern;
    return response;
  }
  if (path_known) {
    Response response = error_response(405, "method_not_allowed",
                                       request.method + " is not allowed here (" + allowed + ")");
    response.headers.emplace_back("Allow", allowed);
    return response;
  }
  if (!is_api && (request.method == "GET" || request.method == "HEAD") &&
      !(target.segments.size() == 1 &&
        (target.segments[0] == "healthz" || target.segments[0] == "metrics"))) {
    Response response = static_file(request, target, services.settings.web_root);
    response.route = "static";
    return response;
  }
  return error_response(404, "not_found", "no route for " + request.method + " " + target.path);
}

}  // namespace

std::span<const Route> api_routes() {
  return kRoutes;
}

Response handle_request(const Request& request, Services& services) {
  return guarded(request, [&] { return dispatch(request, services); });
}

}  // namespace vp::server
