#include "similarity/aligned_sphere.h"

#include "common/error.h"

namespace vp {

std::vector<double> aligned_sphere(const SphereInterpolator& interpolator,
                                   std::span<const double> floating, const Matrix3& rotation,
                                   Interpolation interpolation) {
  VP_CHECK(floating.size() == interpolator.size());
  const Matrix3 inverse = transpose(rotation);  // a rotation (or rotated mirror): R^-1 = R^T
  std::vector<double> out(floating.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Vec3 source = inverse * interpolator.directions()[i];
    if (interpolation == Interpolation::nearest) {
      out[i] = floating[interpolator.nearest(source)];
    } else {
      const BarycentricSample sample = interpolator.barycentric(source);
      double value = 0;
      for (int k = 0; k < 3; ++k) value += sample.weights[k] * floating[sample.viewpoints[k]];
      out[i] = value;
    }
  }
  return out;
}

std::vector<double> sphere_difference(std::span<const double> fixed,
                                      std::span<const double> aligned) {
  VP_CHECK(fixed.size() == aligned.size());
  std::vector<double> out(fixed.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = fixed[i] - aligned[i];
  return out;
}

}  // namespace vp
