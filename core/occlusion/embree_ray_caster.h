#pragma once
// The RayCaster of hemisphere_occlusion.h over an Embree scene.
#include "occlusion/hemisphere_occlusion.h"
#include "visibility/embree_scene.h"

namespace vp {

/// A thread-safe caster on `scene` (which must outlive it).
RayCaster embree_ray_caster(const EmbreeScene& scene);

}  // namespace vp
