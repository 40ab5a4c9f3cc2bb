// "Why similar": one stored model against another, with the registration's rotation and every
// sphere of the two descriptors side by side, the match's turned onto the query's viewpoints, and
// their per-viewpoint difference.
#include "routes/handlers.h"
#include "routes/responses.h"
#include "similarity/aligned_sphere.h"
#include "sphere/viewpoint_sphere.h"
#include "store/content_hash.h"

namespace vp::server {
namespace {

/// The descriptor's spheres by name, as registration compares them (after the server's scale
/// normalization). Every sphere the descriptor holds is listed here and nowhere else.
std::vector<std::pair<std::string, std::vector<double>>> named_spheres(
    const Descriptor& descriptor, ScaleNormalization normalization) {
  std::vector<std::pair<std::string, std::vector<double>>> spheres;
  for (const auto& [name, values] :
       {std::pair<const char*, const std::vector<float>*>{"vmi", &descriptor.vmi},
        {"saliency", &descriptor.saliency}}) {
    const std::vector<float> scaled = normalized_sphere(*values, normalization);
    spheres.emplace_back(name, std::vector<double>(scaled.begin(), scaled.end()));
  }
  return spheres;
}

QueryDescriptor stored_descriptor(const std::string& id, Services& services) {
  const auto descriptor = is_model_id(id) ? services.search.stored(id) : std::nullopt;
  if (!descriptor) throw HttpError(404, "not_found", "no model " + id);
  return *descriptor;
}

nlohmann::json model_summary(const std::string& id, Services& services) {
  const auto model = services.store.find_model(id);
  return {{"id", id}, {"name", model ? model->name : id}, {"up", model ? model->up_axis : "+Z"}};
}

}  // namespace

Response compare_models(const RouteCall& call, Services& services) {
  const std::string& query_id = call.parameters.at(0);
  const std::string& match_id = call.parameters.at(1);
  const QueryDescriptor query = stored_descriptor(query_id, services);
  const QueryDescriptor match = stored_descriptor(match_id, services);
  const Comparer& comparer = services.search.comparer();
  const std::size_t n = comparer.plan().viewpoint_count();
  if (query.descriptor.viewpoint_count() != n || match.descriptor.viewpoint_count() != n) {
    throw HttpError(409, "conflict",
                    "the two models were analysed on other viewpoint spheres than this server's " +
                        std::to_string(n) + " viewpoints");
  }
  const Dissimilarity dissimilarity = comparer.compare(query.descriptor, match.descriptor);
  // One rotation turns the match onto the query for every sphere shown.
  const Matrix3& rotation = dissimilarity.vmi.rotation;
  const SphereInterpolator& interpolator = comparer.plan().interpolator();
  const Interpolation interpolation = comparer.plan().interpolation();

  const auto normalization = comparer.settings().normalization;
  const auto query_spheres = named_spheres(query.descriptor, normalization);
  const auto match_spheres = named_spheres(match.descriptor, normalization);
  nlohmann::json spheres = nlohmann::json::object();
  for (std::size_t s = 0; s < query_spheres.size(); ++s) {
    const auto& [name, fixed] = query_spheres[s];
    const std::vector<double> aligned =
        aligned_sphere(interpolator, match_spheres[s].second, rotation, interpolation);
    spheres[name] = {{"query", fixed},
                     {"match_aligned", aligned},
                     {"difference", sphere_difference(fixed, aligned)}};
  }
  const ViewpointSphere sphere = make_viewpoint_sphere(level_for_viewpoint_count(n));
  nlohmann::json viewpoints = nlohmann::json::array();
  for (const Vec3& p : sphere.positions) viewpoints.push_back({p.x, p.y, p.z});
  return json_response(200, {{"query", model_summary(query_id, services)},
                             {"match", model_summary(match_id, services)},
                             {"d", dissimilarity.d},
                             {"d_vmi", dissimilarity.d_vmi},
                             {"d_saliency", dissimilarity.d_saliency},
                             {"rotation", rotation.m},
                             {"viewpoints", viewpoints},
                             {"spheres", spheres}});
}

}  // namespace vp::server
