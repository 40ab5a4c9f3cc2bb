#pragma once
// Computing a(o,v) for every viewpoint with Embree.
//
// Image estimator: a pinhole image per viewpoint; each pixel whose ray hits triangle o adds that
// pixel's exact solid angle to a(o,v). Object estimator: the exact solid angle of each triangle at
// v times its visible fraction, estimated by occlusion rays to stratified sample points on the
// triangle; it does not lose triangles smaller than a pixel.
#include <cstddef>
#include <functional>

#include "mesh/mesh.h"
#include "sphere/viewpoint_sphere.h"
#include "visibility/projected_areas.h"

namespace vp {

enum class Estimator { image, object };

struct VisibilitySettings {
  Estimator estimator = Estimator::image;
  int width = 640;  ///< image estimator: resolution
  int height = 480;
  int object_samples =
      16;  ///< object estimator: sample points per triangle (a square number is best)
};

/// Called with (viewpoints done, total) from worker threads; must be thread-safe and cheap.
using ProgressCallback = std::function<void(std::size_t, std::size_t)>;

/// a(o,v) for all viewpoints of the sphere; the mesh is expected normalized (unit sphere).
ProjectedAreas compute_projected_areas(const Mesh& mesh, const ViewpointSphere& sphere,
                                       const VisibilitySettings& settings,
                                       const ProgressCallback& progress = {});

/// Solid angle of triangle (a,b,c) seen from the origin (Van Oosterom & Strackee 1983), sr.
double triangle_solid_angle(const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace vp
