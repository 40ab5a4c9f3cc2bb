#pragma once
// The RayCaster of hemisphere_occlusion.h on an Embree scene (closest hits of
// visibility/closest_hit.h).
#include "occlusion/hemisphere_occlusion.h"
#include "visibility/closest_hit.h"

namespace vp {

/// A thread-safe caster on `scene` (which must outlive it).
RayCaster embree_ray_caster(const EmbreeScene& scene);

}  // namespace vp
