#pragma once
// Spherical registration (thesis 7.2): the minimum over rotations of the L2 distance between a
// fixed sphere and the rotated floating sphere, (7.1) for VMI spheres and (7.2) for saliency
// spheres.
#include <memory>
#include <span>
#include <utility>

#include "similarity/registration_plan.h"

namespace vp {

enum class RotationSearch {
  so3,          ///< all of SO(3), on the spheres' harmonic expansions (so3_correlation.h)
  thesis_grid,  ///< R_Z(theta) R_Y(phi) on a fixed step (thesis 7.2, two degrees of freedom)
};

struct RegistrationSettings {
  RotationSearch search = RotationSearch::so3;
  double step_degrees = 5;                               ///< thesis grid step
  Interpolation interpolation = Interpolation::nearest;  ///< thesis: nearest
  bool mirror = false;                                   ///< also match mirror images
};

/// The thesis grid's plan for spheres of `sphere_level` (built once, shared by every pair).
std::shared_ptr<const RegistrationPlan> make_registration_plan(
    int sphere_level, const RegistrationSettings& settings);

struct Registration {
  double distance = 0;   ///< L2 distance at the best rotation, eq. (7.1)/(7.2)
  Matrix3 rotation;      ///< the rotation applied to the floating sphere
  GridRotation nearest;  ///< the grid rotation the search settled on
};

/// min over the plan's rotations of ||fixed - R floating||.
Registration register_spheres(const RegistrationPlan& plan, std::span<const float> fixed,
                              std::span<const float> floating);

/// Two descriptors, each registered on its own (as the thesis): the same results as
/// register_spheres(fixed_a, floating_a) and register_spheres(fixed_b, floating_b), with the grid
/// maps read once for both when the interpolation is nearest.
std::pair<Registration, Registration> register_each(const RegistrationPlan& plan,
                                                    std::span<const float> fixed_a,
                                                    std::span<const float> floating_a,
                                                    std::span<const float> fixed_b,
                                                    std::span<const float> floating_b);

struct JointRegistration {
  double distance_a = 0;  ///< ||fixed_a - R floating_a||
  double distance_b = 0;  ///< ||fixed_b - R floating_b||
  Matrix3 rotation;
  GridRotation nearest;
};

/// One rotation R for two descriptors, minimizing alpha ||fa - R ga|| + (1 - alpha) ||fb - R gb||
/// (the combination of 7.3 with a shared rotation).
JointRegistration register_jointly(const RegistrationPlan& plan, std::span<const float> fixed_a,
                                   std::span<const float> floating_a,
                                   std::span<const float> fixed_b,
                                   std::span<const float> floating_b, double alpha);

}  // namespace vp
