#include "mesh/mesh.h"

#include "common/error.h"

namespace vp {

namespace {

Vec3 doubled_area_vector(const Mesh& mesh, std::size_t t) {
  const auto& tri = mesh.triangles[t];
  const Vec3& a = mesh.vertices[tri[0]];
  return cross(mesh.vertices[tri[1]] - a, mesh.vertices[tri[2]] - a);
}

}  // namespace

double triangle_area(const Mesh& mesh, std::size_t t) {
  return 0.5 * norm(doubled_area_vector(mesh, t));
}

std::vector<double> triangle_areas(const Mesh& mesh) {
  std::vector<double> areas(mesh.triangles.size());
  for (std::size_t t = 0; t < areas.size(); ++t) areas[t] = triangle_area(mesh, t);
  return areas;
}

Vec3 triangle_normal(const Mesh& mesh, std::size_t t) {
  return normalized(doubled_area_vector(mesh, t));
}

Vec3 triangle_centroid(const Mesh& mesh, std::size_t t) {
  const auto& tri = mesh.triangles[t];
  return (mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]) / 3.0;
}

double surface_area(const Mesh& mesh) {
  double total = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) total += triangle_area(mesh, t);
  return total;
}

std::vector<double> area_weighted_vertex_values(const Mesh& mesh,
                                                std::span<const double> per_triangle) {
  VP_CHECK(per_triangle.size() == mesh.triangles.size());
  std::vector<double> sum(mesh.vertices.size(), 0.0);
  std::vector<double> weight(mesh.vertices.size(), 0.0);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const double area = triangle_area(mesh, t);
    for (const auto v : mesh.triangles[t]) {
      sum[v] += area * per_triangle[t];
      weight[v] += area;
    }
  }
  for (std::size_t v = 0; v < sum.size(); ++v) {
    if (weight[v] > 0) sum[v] /= weight[v];
  }
  return sum;
}

}  // namespace vp
