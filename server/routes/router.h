#pragma once
// The router: every route of the API as a (method, pattern, access, cost, handler) row, matched
// against the decoded path; authorization, error mapping and the static web client around the
// handlers.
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

/// Where a route runs: cheap routes on the handler threads that also answer /healthz; heavy ones
/// (parsing a mesh, analysing a query mesh, registering many pairs) on the bounded heavy pool.
/// Some are heavy only for some requests: exhaustive similarity, and the geometry of a model
/// stored before geometry was kept (parsed once).
enum class Cost { cheap, heavy, heavy_if_exhaustive, heavy_until_geometry_stored };

struct Route {
  const char* method;
  const char* pattern;  ///< e.g. "/api/models/{id}/similar"
  Access access;
  Cost cost;
  RouteHandler handler;
};

/// Every API route (the static web client is served for any other GET outside /api).
std::span<const Route> api_routes();

/// Decides on the headers alone, before the body is read: a refusal (401 when the route needs the
/// key and the request does not carry it, 400 for a malformed target) and whether the request is
/// heavy. Never blocks: it reads no database (only the store's in-memory list of models whose
/// geometry is not stored yet).
Admission admit_request(const Request& request, Services& services);

/// Answers one request: never throws, every failure becomes a JSON error.
Response handle_request(const Request& request, Services& services);

}  // namespace vp::server
