// "Why similar": one stored model against another, with the registration's rotation and every
// sphere of the two descriptors side by side, the match's turned onto the query's viewpoints, and
// their per-viewpoint difference.
#include "routes/handlers.h"
#include "routes/responses.h"
#include "similarity/aligned_sphere.h"
#include "similarity/sphere_interpolation.h"
#include "sphere/viewpoint_sphere.h"
#include "store/content_hash.h"

namespace vp::server {
namespace {

StoredDescriptor stored_descriptor(const std::string& id, Services& services) {
  auto stored = is_model_id(id) ? services.store.descriptor(id) : std::nullopt;
  if (!stored) throw Error(ErrorCode::not_found, "no model " + id);
  return std::move(*stored);
}

nlohmann::json model_summary(const std::string& id, Services& services) {
  const auto model = services.store.find_model(id);
  return {{"id", id}, {"name", model ? model->name : id}, {"up", model ? model->up_axis : "+Z"}};
}

std::vector<double> as_doubles(const std::vector<float>& values) {
  return {values.begin(), values.end()};
}

}  // namespace

Response compare_models(const RouteCall& call, Services& services) {
  const std::string& query_id = call.parameters.at(0);
  const std::string& match_id = call.parameters.at(1);
  const StoredDescriptor query = stored_descriptor(query_id, services);
  const StoredDescriptor match = stored_descriptor(match_id, services);
  const Comparer& comparer = services.search.comparer();
  const std::size_t n = comparer.viewpoint_count();
  if (query.descriptor.viewpoint_count() != n || match.descriptor.viewpoint_count() != n) {
    throw Error(ErrorCode::conflict,
                "the two models were analysed on other viewpoint spheres than this server's " +
                    std::to_string(n) + " viewpoints");
  }
  // The signatures the index holds, so the distance and rotation are those /similar answered.
  const auto held_query = services.index.find(query_id);
  const auto held_match = services.index.find(match_id);
  const Dissimilarity dissimilarity =
      held_query && held_match ? comparer.compare(held_query->signature, held_match->signature)
                               : comparer.compare(query.descriptor, match.descriptor);
  // One rotation turns the match onto the query for every sphere shown.
  const Matrix3& rotation = dissimilarity.rotation;
  const ViewpointSphere sphere = make_viewpoint_sphere(level_for_viewpoint_count(n));
  const SphereInterpolator interpolator(sphere);
  const auto normalization = comparer.settings().normalization;
  nlohmann::json spheres = nlohmann::json::object();
  for (const SphereDistance& compared : dissimilarity.spheres) {
    const std::vector<double> fixed =
        as_doubles(normalized_sphere(query.descriptor.sphere(compared.kind), normalization));
    const std::vector<double> aligned = aligned_sphere(
        interpolator,
        as_doubles(normalized_sphere(match.descriptor.sphere(compared.kind), normalization)),
        compared.registration.rotation, Interpolation::barycentric);
    double weight = 0;
    for (const auto& w : comparer.settings().weights) {
      if (w.kind == compared.kind) weight = w.weight;
    }
    spheres[sphere_name(compared.kind)] = {{"query", fixed},
                                           {"match_aligned", aligned},
                                           {"difference", sphere_difference(fixed, aligned)},
                                           {"d", compared.distance},
                                           {"weight", weight}};
  }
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
