// Dissimilarity reports over stored models: every pair registered once (thesis 7.3), as JSON, or
// rendered by core/report as CSV, an SVG or PNG dissimilarity map, or a self-contained HTML report.
#include <algorithm>
#include <unordered_set>

#include "render/png.h"
#include "report/dissimilarity_map.h"
#include "report/html_report.h"
#include "routes/handlers.h"
#include "routes/responses.h"
#include "store/content_hash.h"

namespace vp::server {
namespace {

/// The ids of a comma-separated list, in order, each once (a repeat would only repeat a row and a
/// column); linear in the length of the list.
std::vector<std::string> split_ids(const std::string& text) {
  std::vector<std::string> ids;
  std::unordered_set<std::string> seen;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const auto comma = text.find(',', begin);
    const auto end = comma == std::string::npos ? text.size() : comma;
    std::string id = text.substr(begin, end - begin);
    if (!id.empty() && seen.insert(id).second) ids.push_back(std::move(id));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return ids;
}

}  // namespace

Response dissimilarity_report(const RouteCall& call, Services& services) {
  const auto ids_it = call.target.query.find("ids");
  std::vector<std::string> ids;
  if (ids_it == call.target.query.end() || ids_it->second == "all") {
    for (const ModelRecord& model : services.store.list_models({})) ids.push_back(model.id);
  } else {
    ids = split_ids(ids_it->second);
  }
  const std::string format =
      call.target.query.count("format") ? call.target.query.at("format") : "json";
  static const char* formats[] = {"json", "csv", "svg", "png", "html"};
  if (std::find(std::begin(formats), std::end(formats), format) == std::end(formats)) {
    throw Error(ErrorCode::invalid_argument, "format must be json, csv, svg, png or html");
  }
  if (ids.size() < 2) throw Error(ErrorCode::invalid_argument, "a report needs at least two ids");
  if (ids.size() > services.settings.max_report_models) {
    throw Error(
        ErrorCode::invalid_argument,
        "at most " + std::to_string(services.settings.max_report_models) + " models per report");
  }
  std::vector<std::string> names;
  std::vector<Descriptor> descriptors;
  for (const std::string& id : ids) {
    const auto model = is_model_id(id) ? services.store.find_model(id) : std::nullopt;
    const auto stored = model ? services.store.descriptor(id) : std::nullopt;
    if (!stored) throw Error(ErrorCode::not_found, "no model " + id);
    if (!descriptors.empty() &&
        stored->descriptor.viewpoint_count() != descriptors.front().viewpoint_count()) {
      throw Error(ErrorCode::conflict, "models analyzed with different viewpoint counts");
    }
    names.push_back(model->name);
    descriptors.push_back(stored->descriptor);
  }
  const DissimilarityMatrices matrices =
      dissimilarity_matrices(services.search.comparer(), descriptors, 0);
  if (format == "csv") {
    return binary_response("text/csv; charset=utf-8", dissimilarity_csv(names, matrices.d));
  }
  const std::string title = "Dissimilarity D, eq. (7.3)";
  if (format == "svg") {
    return binary_response("image/svg+xml", dissimilarity_map_svg(names, matrices.d, title));
  }
  if (format == "png") {
    const auto png = encode_png(dissimilarity_map_image(names, matrices.d, title).image);
    return binary_response("image/png", std::string(png.begin(), png.end()));
  }
  if (format == "html") {
    std::vector<ReportModel> models;
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const auto thumbnail = services.store.thumbnail(ids[i]);
      std::vector<std::uint8_t> png;
      if (thumbnail) {
        for (const std::byte b : *thumbnail) png.push_back(static_cast<std::uint8_t>(b));
      }
      models.push_back({names[i], std::move(png)});
    }
    return binary_response(
        "text/html; charset=utf-8",
        similarity_report_html(models, {matrices.d, matrices.sphere(SphereKind::vmi),
                                        matrices.sphere(SphereKind::saliency)}));
  }
  nlohmann::json models = nlohmann::json::array();
  for (std::size_t i = 0; i < ids.size(); ++i)
    models.push_back({{"id", ids[i]}, {"name", names[i]}});
  return json_response(200, {{"models", models},
                             {"d", matrices.d},
                             {"d_vmi", matrices.sphere(SphereKind::vmi)},
                             {"d_saliency", matrices.sphere(SphereKind::saliency)}});
}

}  // namespace vp::server
