#pragma once
// Closest-hit queries on an Embree scene, one ray at a time: the generic ray query the renderer and
// the occlusion's RayCaster (occlusion/embree_ray_caster.h) both use.
#include <cstdint>
#include <limits>

#include "common/vec3.h"
#include "visibility/embree_scene.h"

namespace vp {

struct SurfaceHit {
  double distance = std::numeric_limits<double>::infinity();  ///< along the ray; +inf on a miss
  std::uint32_t triangle = RTC_INVALID_GEOMETRY_ID;
  double u = 0, v = 0;  ///< barycentric weights of the triangle's second and third vertices

  bool hit() const { return triangle != RTC_INVALID_GEOMETRY_ID; }
};

/// The first surface along the ray from `origin` in `direction` (thread-safe).
SurfaceHit closest_hit(const EmbreeScene& scene, const Vec3& origin, const Vec3& direction);

}  // namespace vp
