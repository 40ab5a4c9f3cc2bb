#pragma once
// The handlers of the API routes (one group per file: model_routes, query_routes, ops_routes,
// static_routes).
#include "routes/router.h"

namespace vp::server {

Response upload_model(const RouteCall& call, Services& services);
Response list_models(const RouteCall& call, Services& services);
Response get_model(const RouteCall& call, Services& services);
Response update_model(const RouteCall& call, Services& services);
Response delete_model(const RouteCall& call, Services& services);
Response get_descriptor(const RouteCall& call, Services& services);
Response get_views(const RouteCall& call, Services& services);
Response get_thumbnail(const RouteCall& call, Services& services);
Response get_saliency(const RouteCall& call, Services& services);
Response get_ao(const RouteCall& call, Services& services);
Response get_mesh(const RouteCall& call, Services& services);
Response get_geometry(const RouteCall& call, Services& services);
Response get_job(const RouteCall& call, Services& services);
Response list_jobs(const RouteCall& call, Services& services);

Response similar_models(const RouteCall& call, Services& services);
Response query_by_mesh(const RouteCall& call, Services& services);
Response dissimilarity_report(const RouteCall& call, Services& services);
Response compare_models(const RouteCall& call, Services& services);

Response health(const RouteCall& call, Services& services);
Response metrics(const RouteCall& call, Services& services);

/// GET of the web client: "/" is index.html, "/vendor/three/..." maps into node_modules/three.
Response static_file(const Request& request, const Target& target, const std::string& web_root);

}  // namespace vp::server
