#pragma once
// What spherical registration (thesis 7.2) can compute once and share: the rotation grid and, for
// each rotation, where every fixed viewpoint lands on the floating sphere (nearest viewpoint, or
// barycentric weights). These depend only on the sphere layout and the grid, never on the models,
// so one immutable plan serves every pair and every thread.
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "similarity/rotation.h"
#include "similarity/sphere_interpolation.h"
#include "sphere/viewpoint_sphere.h"

namespace vp {

enum class Interpolation {
  nearest,      ///< value of the closest viewpoint (thesis 7.2)
  barycentric,  ///< linear blend on the icosphere face containing the direction
};

/// One rotation of a grid, with the thesis's parameters when it comes from the thesis grid.
struct GridRotation {
  Matrix3 matrix;
  double theta_degrees = 0;  ///< R_Z parameter (thesis grid only)
  double phi_degrees = 0;    ///< R_Y parameter (thesis grid only)
  bool mirrored = false;     ///< the matrix includes the reflection z -> -z
};

/// The thesis grid: R_Z(theta) R_Y(phi), theta in [0, 360) and phi in [0, 180] by `step_degrees`
/// (7.2); with `mirror`, each rotation also composed with the reflection z -> -z.
std::vector<GridRotation> thesis_rotation_grid(double step_degrees, bool mirror);

class RegistrationPlan {
 public:
  RegistrationPlan(const ViewpointSphere& sphere, std::vector<GridRotation> rotations,
                   Interpolation interpolation);

  std::size_t viewpoint_count() const { return interpolator_.size(); }
  std::size_t rotation_count() const { return rotations_.size(); }
  int sphere_level() const { return sphere_level_; }
  Interpolation interpolation() const { return interpolation_; }
  const GridRotation& rotation(std::size_t r) const { return rotations_[r]; }
  const SphereInterpolator& interpolator() const { return interpolator_; }

  /// Squared L2 distance (7.1, 7.2) between `fixed` and `floating` rotated by grid rotation r,
  /// summed over viewpoints [first, last) and added to `sum`; stops early and returns a value >=
  /// `give_up_at` once the partial sum reaches it. Viewpoint ids are coarse to fine (the first 12,
  /// 42, 162, ... form coarser spheres), so any prefix is spread over the whole sphere.
  float squared_distance(std::size_t r, std::span<const float> fixed,
                         std::span<const float> floating, float give_up_at, std::size_t first = 0,
                         std::size_t last = SIZE_MAX, float sum = 0) const;

  /// Both squared distances of two spheres at once (nearest interpolation only): `fixed_pairs` and
  /// `floating_pairs` hold the (a, b) values of each viewpoint interleaved, so one map index reads
  /// both. Adds over viewpoints [first, last) to sum_a and sum_b and stops early once either
  /// reaches its bound; returns the viewpoint it stopped at (`last` when it did not stop).
  std::size_t squared_distances(std::size_t r, std::span<const float> fixed_pairs,
                                std::span<const float> floating_pairs, float& sum_a, float& sum_b,
                                float give_up_a, float give_up_b, std::size_t first,
                                std::size_t last) const;

  /// The squared distance for any rotation matrix, interpolating on the fly (for local
  /// refinement); stops early as above.
  float squared_distance(const Matrix3& rotation, std::span<const float> fixed,
                         std::span<const float> floating,
                         float give_up_at = std::numeric_limits<float>::infinity()) const;

 private:
  int sphere_level_ = 0;
  Interpolation interpolation_;
  SphereInterpolator interpolator_;
  std::vector<GridRotation> rotations_;
  // nearest: #rotations x #N viewpoint indices; barycentric: #rotations x #N x 3 indices and
  // weights.
  std::vector<std::uint16_t> indices_;
  std::vector<float> weights_;
};

}  // namespace vp
