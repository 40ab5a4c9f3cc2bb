#include "json_output.h"

#include <iostream>

namespace vp::cli {

nlohmann::json vec3_json(const Vec3& v) {
  return nlohmann::json::array({v.x, v.y, v.z});
}

nlohmann::json mesh_json(const PreparedMesh& mesh) {
  return {{"triangles", mesh.loaded.mesh.triangles.size()},
          {"vertices", mesh.loaded.mesh.vertices.size()},
          {"area", surface_area(mesh.loaded.mesh)},
          {"degenerate_dropped", mesh.loaded.degenerate_dropped},
          {"format", mesh.loaded.format}};
}

nlohmann::json settings_json(const ChannelSettings& s) {
  return {{"viewpoints", s.viewpoints},
          {"resolution", {s.visibility.width, s.visibility.height}},
          {"input", s.input == InputDistribution::area ? "area" : "uniform"},
          {"estimator", s.visibility.estimator == Estimator::image ? "image" : "object"},
          {"samples", s.visibility.object_samples},
          {"sphere_radius", s.sphere_radius}};
}

void print_json(const nlohmann::json& document) {
  // Non-finite numbers would print as null; the measures are finite by construction.
  std::cout << document.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
}

}  // namespace vp::cli
