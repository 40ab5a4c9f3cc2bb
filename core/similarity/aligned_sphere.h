#pragma once
// A floating sphere turned by a registration's rotation and read at the fixed sphere's viewpoints,
// so two models' spheres can be shown and subtracted viewpoint by viewpoint (the "why similar"
// view of a match).
#include <span>
#include <vector>

#include "similarity/registration_plan.h"

namespace vp {

/// out[i] = floating(R^T v_i) for each viewpoint direction v_i of `interpolator`: the floating
/// sphere rotated by R, as registration (7.1, 7.2) compares it with the fixed sphere. #N values.
std::vector<double> aligned_sphere(const SphereInterpolator& interpolator,
                                   std::span<const double> floating, const Matrix3& rotation,
                                   Interpolation interpolation);

/// fixed[i] - aligned[i]: its L2 norm is the registered distance at that rotation.
std::vector<double> sphere_difference(std::span<const double> fixed,
                                      std::span<const double> aligned);

}  // namespace vp
