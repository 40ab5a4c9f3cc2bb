// Dissimilarity reports over stored models: every pair registered once (thesis 7.3), as JSON or CSV.
#include <algorithm>
#include <sstream>

#include "routes/handlers.h"
#include "routes/responses.h"
#include "store/content_hash.h"

namespace vp::server {
namespace {

std::vector<std::string> split_ids(const std::string& text) {
  std::vector<std::string> ids;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const auto comma = text.find(',', begin);
    const auto end = comma == std::string::npos ? text.size() : comma;
    const std::string id = text.substr(begin, end - begin);
    // A repeated id would only repeat a row and a column.
    if (!id.empty() && std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return ids;
}

std::string csv_field(const std::string& text) {
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

Response dissimilarity_report(const RouteCall& call, Services& services) {
  const auto ids_it = call.target.query.find("ids");
  std::vector<std::string> ids;
  if (ids_it == call.target.query.end() || ids_it->second == "all") {
    for (const ModelRecord& model : services.store.list_models()) ids.push_back(model.id);
  } else {
    ids = split_ids(ids_it->second);
  }
  const std::string format =
      call.target.query.count("format") ? call.target.query.at("format") : "json";
  if (format != "json" && format != "csv") {
    throw HttpError(400, "invalid_argument", "format must be json or csv");
  }
  if (ids.size() < 2) throw HttpError(400, "invalid_argument", "a report needs at least two ids");
  if (ids.size() > services.settings.max_report_models) {
    throw HttpError(400, "invalid_argument",
                    "at most " + std::to_string(services.settings.max_report_models) +
                        " models per report");
  }
  std::vector<std::string> names;
  std::vector<Descriptor> descriptors;
  for (const std::string& id : ids) {
    const auto model = is_model_id(id) ? services.store.find_model(id) : std::nullopt;
    const auto descriptor = model ? services.search.stored(id) : std::nullopt;
    if (!descriptor) throw HttpError(404, "not_found", "no model " + id);
    if (!descriptors.empty() &&
        descriptor->descriptor.viewpoint_count() != descriptors.front().viewpoint_count()) {
      throw HttpError(409, "conflict", "models analyzed with different viewpoint counts");
    }
    names.push_back(model->name);
    descriptors.push_back(descriptor->descriptor);
  }
  const DissimilarityMatrices matrices =
      dissimilarity_matrices(services.search.comparer(), descriptors, 0);
  if (format == "csv") {
    std::ostringstream out;
    out << "id_a,name_a,id_b,name_b,d,d_vmi,d_saliency\n";
    for (std::size_t i = 0; i < ids.size(); ++i) {
      for (std::size_t j = 0; j < ids.size(); ++j) {
        if (i == j) continue;
        out << ids[i] << "," << csv_field(names[i]) << "," << ids[j] << "," << csv_field(names[j])
            << "," << matrices.d[i][j] << "," << matrices.d_vmi[i][j] << ","
            << matrices.d_saliency[i][j] << "\n";
      }
    }
    return binary_response("text/csv; charset=utf-8", out.str());
  }
  nlohmann::json models = nlohmann::json::array();
  for (std::size_t i = 0; i < ids.size(); ++i) models.push_back({{"id", ids[i]}, {"name", names[i]}});
  return json_response(200, {{"models", models},
                             {"d", matrices.d},
                             {"d_vmi", matrices.d_vmi},
                             {"d_saliency", matrices.d_saliency}});
}

}  // namespace vp::server
