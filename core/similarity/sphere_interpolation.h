#pragma once
// Evaluating a sphere of viewpoint values at any direction (the interpolator of thesis 7.2): the
// nearest viewpoint (the thesis's choice) or barycentric weights on the icosphere face that
// contains the direction. Lookups are O(1): a cube-map table seeds a greedy walk over icosphere
// neighbours, which ends at the nearest viewpoint because the icosphere is a Delaunay
// triangulation.
#include <array>
#include <cstdint>
#include <vector>

#include "common/vec3.h"
#include "sphere/viewpoint_sphere.h"

namespace vp {

/// Three viewpoints and weights (sum 1) whose blend is a value at a direction.
struct BarycentricSample {
  std::array<std::uint32_t, 3> viewpoints{};
  std::array<float, 3> weights{};
};

class SphereInterpolator {
 public:
  explicit SphereInterpolator(const ViewpointSphere& sphere);

  /// Index of the viewpoint nearest to `direction` (any length, not zero).
  std::uint32_t nearest(const Vec3& direction) const;
  /// The face containing `direction` and its barycentric (gnomonic) weights.
  BarycentricSample barycentric(const Vec3& direction) const;

  std::size_t size() const { return directions_.size(); }
  const std::vector<Vec3>& directions() const { return directions_; }

 private:
  std::size_t cell_of(const Vec3& unit) const;

  std::vector<Vec3> directions_;  // unit viewpoint directions
  std::vector<std::vector<std::uint32_t>> neighbours_;
  std::vector<std::array<std::uint32_t, 3>> faces_;
  std::vector<std::vector<std::uint32_t>> faces_of_vertex_;
  std::vector<std::uint32_t> seed_of_cell_;  // 6 * resolution^2 cube-map cells
  int resolution_ = 0;
};

}  // namespace vp
