#include "occlusion/embree_ray_caster.h"

namespace vp {

RayCaster embree_ray_caster(const EmbreeScene& scene) {
  return [&scene](const Vec3& origin, const Vec3& direction) {
    return closest_hit(scene, origin, direction).distance;
  };
}

}  // namespace vp
