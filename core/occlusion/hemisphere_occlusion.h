#pragma once
// Classic ambient occlusion (2.14) and obscurances (2.10) by cosine-weighted hemisphere rays, for
// comparison with the information-theoretic occlusion. The estimators take a ray-casting callback,
// so the math is tested without a ray tracer; embree_ray_caster.h adapts Embree.
#include <cstdint>
#include <functional>
#include <vector>

#include "common/vec3.h"
#include "mesh/mesh.h"

namespace vp {

/// Distance from `origin` along the unit `direction` to the first surface hit, +infinity when the
/// ray escapes. Called from several threads at once.
using RayCaster = std::function<double(const Vec3& origin, const Vec3& direction)>;

struct HemisphereSettings {
  int rays_per_triangle = 64;  ///< cosine-weighted rays, each from its own stratified point
  std::uint32_t seed = 1;      ///< sampling is deterministic for a seed, whatever the threading
  double offset = 1e-4;        ///< ray origins lifted this far along the normal against self-hits
};

/// Ambient occlusion per triangle, eq. (2.14), as the open fraction 1 - A(x): the cosine-weighted
/// share of hemisphere rays that escape, so 1 is open and 0 closed like the other estimators (#F).
std::vector<double> hemisphere_ambient_occlusion(const Mesh& mesh, const RayCaster& cast,
                                                 const HemisphereSettings& settings);

/// Obscurance rho(d) = sqrt(min(d / dmax, 1)) of a hit at distance d (Iones et al.), fig. 2.2
/// shape.
double obscurance_falloff(double distance, double dmax);

/// Obscurances W(x) per triangle, eq. (2.10): the cosine-weighted mean of rho(d) over hemisphere
/// rays (escaping rays count 1). #F values in [0,1].
std::vector<double> obscurances(const Mesh& mesh, const RayCaster& cast,
                                const HemisphereSettings& settings, double dmax);

}  // namespace vp
