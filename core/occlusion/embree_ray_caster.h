#pragma once
// Closest-hit queries on an Embree scene: the RayCaster of hemisphere_occlusion.h, and the hit
// record the renderer needs.
#include <cstdint>
#include <limits>

#include "occlusion/hemisphere_occlusion.h"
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

/// A thread-safe caster on `scene` (which must outlive it).
RayCaster embree_ray_caster(const EmbreeScene& scene);

}  // namespace vp
