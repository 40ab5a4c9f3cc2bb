#include "routes/router.h"

#include <spdlog/spdlog.h>

#include "http/ascii.h"
#include "routes/handlers.h"
#include "routes/responses.h"

namespace vp::server {
namespace {

constexpr Route kRoutes[] = {
    {"GET", "/healthz", Access::open, Cost::cheap, health},
    {"GET", "/metrics", Access::open, Cost::cheap, metrics},
    {"POST", "/api/models", Access::write, Cost::heavy, upload_model},
    {"GET", "/api/models", Access::read, Cost::cheap, list_models},
    {"GET", "/api/models/{id}", Access::read, Cost::cheap, get_model},
    {"PATCH", "/api/models/{id}", Access::write, Cost::cheap, update_model},
    {"DELETE", "/api/models/{id}", Access::write, Cost::cheap, delete_model},
    {"GET", "/api/models/{id}/descriptor", Access::read, Cost::cheap, get_descriptor},
    {"GET", "/api/models/{id}/views", Access::read, Cost::cheap, get_views},
    {"GET", "/api/models/{id}/thumbnail.png", Access::read, Cost::cheap, get_thumbnail},
    {"GET", "/api/models/{id}/saliency", Access::read, Cost::cheap, get_saliency},
    {"GET", "/api/models/{id}/ao", Access::read, Cost::cheap, get_ao},
    {"GET", "/api/models/{id}/mesh", Access::read, Cost::cheap, get_mesh},
    {"GET", "/api/models/{id}/geometry", Access::read, Cost::heavy_until_geometry_stored,
     get_geometry},
    {"GET", "/api/models/{id}/similar", Access::read, Cost::heavy_if_exhaustive, similar_models},
    {"GET", "/api/models/{id}/compare/{other}", Access::read, Cost::cheap, compare_models},
    {"GET", "/api/jobs", Access::read, Cost::cheap, list_jobs},
    {"GET", "/api/jobs/{id}", Access::read, Cost::cheap, get_job},
    {"POST", "/api/query", Access::read, Cost::heavy, query_by_mesh},
    {"GET", "/api/reports/dissimilarity", Access::read, Cost::heavy, dissimilarity_report},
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

bool method_matches(const Request& request, const Route& route) {
  return request.method == route.method ||
         (request.method == "HEAD" && std::string(route.method) == "GET");
}

/// The route serving this method and path, and its placeholder values, if any.
std::optional<std::pair<const Route*, std::vector<std::string>>> find_route(const Request& request,
                                                                            const Target& target) {
  for (const Route& route : kRoutes) {
    if (!method_matches(request, route)) continue;
    if (auto parameters = match(route, target.segments)) {
      return std::pair(&route, std::move(*parameters));
    }
  }
  return std::nullopt;
}

/// Compares in time that depends only on the lengths, so the key cannot be guessed byte by byte.
bool constant_time_equal(const std::string& a, const std::string& b) {
  unsigned char difference = a.size() == b.size() ? 0 : 1;
  for (std::size_t i = 0; i < a.size(); ++i) {
    difference |= static_cast<unsigned char>(a[i] ^ (b.empty() ? 0 : b[i % b.size()]));
  }
  return difference == 0;
}

/// The credentials of "Authorization: Bearer TOKEN"; the scheme is case-insensitive (RFC 7235
/// 2.1) and may be followed by several spaces.
std::optional<std::string> bearer_token(const std::string& header) {
  const auto space = header.find(' ');
  if (space != 6) return std::nullopt;
  if (ascii_lowercase(header.substr(0, space)) != "bearer") return std::nullopt;
  const auto token = header.find_first_not_of(' ', space);
  if (token == std::string::npos) return std::nullopt;
  return header.substr(token);
}

bool authorized(const Request& request, const ServiceSettings& settings, Access access) {
  if (settings.api_key.empty() || access == Access::open) return true;
  if (access == Access::read && !settings.protect_reads) return true;
  const auto header = request.header("authorization");
  const auto token = header ? bearer_token(*header) : std::nullopt;
  return token && constant_time_equal(*token, settings.api_key);
}

/// ?exhaustive=true; a malformed value is left for the handler to refuse (after its 404 check).
bool exhaustive_asked(const Target& target) {
  try {
    return query_flag(target, "exhaustive", false);
  } catch (const Error&) {
    return false;
  }
}

const Error kUnauthorized(ErrorCode::unauthorized, "missing or wrong API key");

/// Runs `answer`, turning every exception into its JSON error response.
template <typename Answer>
Response guarded(const Request& request, Answer&& answer) {
  try {
    return answer();
  } catch (const Error& e) {
    if (e.code() == ErrorCode::internal) {
      spdlog::error("request {} {} {}: {}", request.request_id, request.method, request.target,
                    e.what());
    }
    return error_response(e);
  } catch (const std::exception& e) {
    spdlog::error("request {} {} {}: {}", request.request_id, request.method, request.target,
                  e.what());
    return error_response(Error(ErrorCode::internal, e.what()));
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
    if (!method_matches(request, route)) {
      allowed += allowed.empty() ? route.method : std::string(", ") + route.method;
      continue;
    }
    Response response = guarded(request, [&] {
      if (!authorized(request, services.settings, route.access)) throw kUnauthorized;
      return route.handler(RouteCall{request, target, std::move(*parameters)}, services);
    });
    response.route = route.pattern;
    return response;
  }
  if (path_known) {
    Response response = error_response(Error(
        ErrorCode::method_not_allowed, request.method + " is not allowed here (" + allowed + ")"));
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
  throw Error(ErrorCode::not_found, "no route for " + request.method + " " + target.path);
}

}  // namespace

std::span<const Route> api_routes() {
  return kRoutes;
}

Admission admit_request(const Request& request, Services& services) {
  Admission admission;
  try {
    const Target target = parse_target(request.target);
    const auto found = find_route(request, target);
    if (!found) return admission;  // 404, 405 or the web client: answered after the body
    const auto& [route, parameters] = *found;
    if (!authorized(request, services.settings, route->access)) {
      admission.refusal = error_response(kUnauthorized);
      admission.refusal->route = route->pattern;
      return admission;
    }
    switch (route->cost) {
      case Cost::cheap:
        break;
      case Cost::heavy:
        admission.heavy = true;
        break;
      case Cost::heavy_if_exhaustive:
        admission.heavy = exhaustive_asked(target);
        break;
      case Cost::heavy_until_geometry_stored:
        admission.heavy = !services.store.geometry_stored(parameters.at(0));
        break;
    }
  } catch (const Error& e) {
    admission.refusal = error_response(e);  // a malformed target
  }
  return admission;
}

Response handle_request(const Request& request, Services& services) {
  return guarded(request, [&] { return dispatch(request, services); });
}

}  // namespace vp::server
