#include "similarity/registration_plan.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/error.h"
#include "similarity/registration_kernels.h"

namespace vp {

namespace {

// Rows of the map for rotation R: fixed viewpoint v_i sees the floating sphere at R^T v_i, since
// the floating sphere rotated by R has value g(R^T x) at x.
Vec3 source_direction(const Matrix3& rotation, const Vec3& fixed_direction) {
  return transpose(rotation) * fixed_direction;
}

// On-the-fly sums check the bound once per block, as the kernels do.
constexpr std::size_t block = 32;

}  // namespace

std::vector<GridRotation> thesis_rotation_grid(double step_degrees, bool mirror) {
  if (!(step_degrees > 0 && step_degrees <= 180)) {
    throw Error(ErrorCode::invalid_argument, "registration step must be in (0, 180] degrees");
  }
  std::vector<GridRotation> grid;
  const int theta_steps = static_cast<int>(std::ceil(360.0 / step_degrees - 1e-9));
  const int phi_steps = static_cast<int>(std::floor(180.0 / step_degrees + 1e-9)) + 1;
  for (int mirrored = 0; mirrored <= (mirror ? 1 : 0); ++mirrored) {
    for (int t = 0; t < theta_steps; ++t) {
      for (int p = 0; p < phi_steps; ++p) {
        GridRotation g;
        g.theta_degrees = t * step_degrees;
        g.phi_degrees = p * step_degrees;
        g.matrix = thesis_rotation(g.theta_degrees, g.phi_degrees);
        g.mirrored = mirrored != 0;
        if (g.mirrored) g.matrix = g.matrix * mirror_z();
        grid.push_back(g);
      }
    }
  }
  return grid;
}

RegistrationPlan::RegistrationPlan(const ViewpointSphere& sphere,
                                   std::vector<GridRotation> rotations, Interpolation interpolation)
    : sphere_level_(sphere.level),
      interpolation_(interpolation),
      interpolator_(sphere),
      rotations_(std::move(rotations)) {
  if (sphere.size() > 65536) {
    throw Error(ErrorCode::invalid_argument, "registration supports at most 65536 viewpoints");
  }
  VP_CHECK(!rotations_.empty());
  const std::size_t n = sphere.size();
  const auto& directions = interpolator_.directions();
  if (interpolation_ == Interpolation::nearest) {
    indices_.resize(rotations_.size() * n);
    for (std::size_t r = 0; r < rotations_.size(); ++r) {
      for (std::size_t i = 0; i < n; ++i) {
        indices_[r * n + i] = static_cast<std::uint16_t>(
            interpolator_.nearest(source_direction(rotations_[r].matrix, directions[i])));
      }
    }
  } else {
    indices_.resize(rotations_.size() * n * 3);
    weights_.resize(rotations_.size() * n * 3);
    for (std::size_t r = 0; r < rotations_.size(); ++r) {
      for (std::size_t i = 0; i < n; ++i) {
        const BarycentricSample s =
            interpolator_.barycentric(source_direction(rotations_[r].matrix, directions[i]));
        for (std::size_t k = 0; k < 3; ++k) {  // planar: three #N maps per rotation (for SIMD)
          indices_[(r * 3 + k) * n + i] = static_cast<std::uint16_t>(s.viewpoints[k]);
          weights_[(r * 3 + k) * n + i] = s.weights[k];
        }
      }
    }
  }
}

float RegistrationPlan::squared_distance(std::size_t r, std::span<const float> fixed,
                                         std::span<const float> floating, float give_up_at,
                                         std::size_t first, std::size_t last, float sum) const {
  const std::size_t n = viewpoint_count();
  VP_CHECK(fixed.size() == n && floating.size() == n && r < rotations_.size());
  last = std::min(last, n);
  if (interpolation_ == Interpolation::nearest) {
    return kernels::nearest_squared_distance(fixed.data(), floating.data(), indices_.data() + r * n,
                                             first, last, sum, give_up_at);
  }
  return kernels::barycentric_squared_distance(
      fixed.data(), floating.data(), indices_.data() + r * n * 3, weights_.data() + r * n * 3, n,
      first, last, sum, give_up_at);
}

std::size_t RegistrationPlan::squared_distances(std::size_t r, std::span<const float> fixed_pairs,
                                                std::span<const float> floating_pairs, float& sum_a,
                                                float& sum_b, float give_up_a, float give_up_b,
                                                std::size_t first, std::size_t last) const {
  const std::size_t n = viewpoint_count();
  VP_CHECK(interpolation_ == Interpolation::nearest && fixed_pairs.size() == 2 * n &&
           floating_pairs.size() == 2 * n && r < rotations_.size());
  return kernels::nearest_squared_distances_pair(fixed_pairs.data(), floating_pairs.data(),
                                                 indices_.data() + r * n, first, std::min(last, n),
                                                 sum_a, sum_b, give_up_a, give_up_b);
}

float RegistrationPlan::squared_distance(const Matrix3& rotation, std::span<const float> fixed,
                                         std::span<const float> floating, float give_up_at) const {
  const std::size_t n = viewpoint_count();
  VP_CHECK(fixed.size() == n && floating.size() == n);
  const auto& directions = interpolator_.directions();
  float sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 source = source_direction(rotation, directions[i]);
    float value = 0;
    if (interpolation_ == Interpolation::nearest) {
      value = floating[interpolator_.nearest(source)];
    } else {
      const BarycentricSample s = interpolator_.barycentric(source);
      value = s.weights[0] * floating[s.viewpoints[0]] + s.weights[1] * floating[s.viewpoints[1]] +
              s.weights[2] * floating[s.viewpoints[2]];
    }
    const float d = fixed[i] - value;
    sum += d * d;
    if ((i + 1) % block == 0 && sum >= give_up_at) return sum;
  }
  return sum;
}

}  // namespace vp
