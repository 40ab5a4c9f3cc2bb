// Retrieval: similar models of a stored model, of an uploaded mesh, and dissimilarity reports.
#include "mesh/load_mesh.h"
#include "pipeline/ingest.h"
#include "routes/handlers.h"
#include "routes/multipart.h"
#include "routes/responses.h"
#include "store/content_hash.h"

namespace vp::server {
namespace {

nlohmann::json matches_json(const std::vector<Match>& matches) {
  nlohmann::json out = nlohmann::json::array();
  for (const Match& m : matches) {
    out.push_back({{"id", m.id},
                   {"name", m.name},
                   {"d", m.d},
                   {"d_vmi", m.d_vmi},
                   {"d_saliency", m.d_saliency},
                   {"rotation", m.rotation.m}});
  }
  return out;
}

std::size_t result_count(const RouteCall& call, Services& services) {
  return static_cast<std::size_t>(
      query_integer(call.target, "k", 10, 1, static_cast<long>(services.settings.max_results)));
}

// The k best matches (route code's one way to search): within the server's budget, each step's
// time observed in /metrics, or exhaustive.
std::vector<Match> best_matches(Services& services, const QueryDescriptor& query, std::size_t k,
                                bool exhaustive) {
  if (exhaustive) return services.search.search(query, k, true);
  SearchReport report;
  std::vector<Match> out = services.search.search(query, k, services.search.budget(), &report);
  const SearchReport::Seconds& s = report.seconds;
  services.metrics.observe_search_step("screen", s.screen);
  services.metrics.observe_search_step("bounds", s.bounds);
  services.metrics.observe_search_step("scores", s.scores);
  services.metrics.observe_search_step("registration", s.registration);
  return out;
}

}  // namespace

Response similar_models(const RouteCall& call, Services& services) {
  // A missing model is a 404 whatever the parameters say.
  const std::string& id = call.parameters.at(0);
  const auto query = is_model_id(id) ? services.search.stored(id) : std::nullopt;
  if (!query) throw Error(ErrorCode::not_found, "no model " + id);
  const std::size_t k = result_count(call, services);
  const bool exhaustive = query_flag(call.target, "exhaustive", false);
  return json_response(200, matches_json(best_matches(services, *query, k, exhaustive)));
}

Response query_by_mesh(const RouteCall& call, Services& services) {
  const std::size_t k = result_count(call, services);
  const bool exhaustive = query_flag(call.target, "exhaustive", false);
  std::string body = call.request.body;
  std::string hint;
  if (const auto boundary = multipart_boundary(call.request.header("content-type").value_or(""))) {
    UploadedFile file = extract_multipart_file(call.request.body, *boundary);
    body = std::move(file.content);
    if (const auto dot = file.filename.rfind('.'); dot != std::string::npos) {
      hint = file.filename.substr(dot + 1);
    }
  }
  if (const auto it = call.target.query.find("format"); it != call.target.query.end()) {
    hint = it->second;
  }
  if (body.empty()) throw Error(ErrorCode::bad_input, "empty mesh file");
  IngestSettings settings = services.settings.ingest;
  settings.descriptors_only = true;
  const ModelAnalysis analysis = ingest_mesh(std::as_bytes(std::span(body.data(), body.size())),
                                             hint, settings, services.search.comparer());
  const QueryDescriptor query = services.search.from_signature(analysis.signature);
  return json_response(200, matches_json(best_matches(services, query, k, exhaustive)));
}

}  // namespace vp::server
