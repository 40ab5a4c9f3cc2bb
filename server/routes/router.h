#pragma once
// The router: every route of the API as a (method, pattern, handler) row, matched against the
// decoded path; authorization, error mapping and the static web client around the handlers.
#include <span>
#include <string>
#include <vector>

#include "http/message.h"
#include "routes/target.h"
#include "services.h"

namespace vp::server {

/// What a handler receives besides the services.
struct RouteCall {
  const Request& request;
  const Target& target;
  std::vector<std::string> parameters;  ///< values of the {placeholders}, in order
};

using RouteHandler = Response (*)(const RouteCall&, Services&);

enum class Access { open, read, write };

struct Route {
  const char* method;
  const char* pattern;  ///< e.g. "/api/models/{id}/similar"
  Access access;
  RouteHandler handler;
};

/// Every API route (the static web client is served for any other GET outside /api).
std::span<const Route> api_routes();

/// Answers one request: never throws, every failure becomes a JSON error.
Response handle_request(const Request& request, Services& services);

}  // namespace vp::server
