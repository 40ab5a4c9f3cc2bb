#pragma once
// Smooth test functions on the sphere (sums of von Mises-Fisher bumps with fixed seeds), sampled at
// the viewpoints of a sphere, optionally rotated: registration must undo the rotation.
#include <cmath>
#include <random>
#include <vector>

#include "similarity/descriptor.h"
#include "similarity/rotation.h"
#include "sphere/viewpoint_sphere.h"

namespace vp::test {

struct Bump {
  Vec3 centre;
  double concentration;
  double amplitude;
};

inline std::vector<Bump> random_bumps(unsigned seed, int count = 6) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0, 1);
  std::vector<Bump> bumps;
  for (int k = 0; k < count; ++k) {
    bumps.push_back({normalized(Vec3{normal(rng), normal(rng), normal(rng)}), 2 + 4 * uniform(rng),
                     0.3 + uniform(rng)});
  }
  return bumps;
}

inline double bump_value(const std::vector<Bump>& bumps, const Vec3& unit) {
  double v = 0;
  for (const auto& b : bumps)
    v += b.amplitude * std::exp(b.concentration * (dot(b.centre, unit) - 1));
  return v;
}

/// The function of `bumps` rotated by `rotation` (value at x is f(rotation^T x)), at each
/// viewpoint.
inline std::vector<float> sample_sphere(const ViewpointSphere& sphere,
                                        const std::vector<Bump>& bumps,
                                        const Matrix3& rotation = {}) {
  std::vector<float> values;
  for (const auto& p : sphere.positions) {
    values.push_back(static_cast<float>(bump_value(bumps, transpose(rotation) * normalized(p))));
  }
  return values;
}

inline Matrix3 random_rotation(unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  return rotation_from_quaternion(normal(rng), normal(rng), normal(rng), normal(rng));
}

/// A descriptor whose every sphere is a smooth function (bumps of its own seed), the model turned
/// by `rotation`, the saliency sphere scaled by `saliency_scale` (as a finer mesh would).
inline Descriptor synthetic_descriptor(const ViewpointSphere& sphere, unsigned seed,
                                       const Matrix3& rotation = {}, double saliency_scale = 1) {
  Descriptor d;
  d.settings.viewpoints = sphere.size();
  for (SphereKind kind : all_sphere_kinds) {
    const unsigned k = static_cast<unsigned>(kind);
    auto values =
        sample_sphere(sphere, random_bumps(seed + 1000 * k, 4 + static_cast<int>(k % 3)), rotation);
    if (kind == SphereKind::saliency) {
      for (auto& v : values) v = static_cast<float>(v * saliency_scale);
    }
    d.set(kind, std::move(values));
  }
  return d;
}

}  // namespace vp::test
