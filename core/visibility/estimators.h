#pragma once
// The two estimators of a(o,v), one viewpoint at a time, each filling a dense per-thread
// accumulator.
#include <cstdint>
#include <vector>

#include "mesh/mesh.h"
#include "visibility/camera.h"
#include "visibility/embree_scene.h"

namespace vp {

/// Dense accumulator over triangles with the list of touched ids, reused across viewpoints.
struct RowAccumulator {
  std::vector<double> area;            ///< #F, zero outside `touched`
  std::vector<std::uint32_t> touched;  ///< ids with area > 0, unordered

  explicit RowAccumulator(std::size_t triangle_count) : area(triangle_count, 0.0) {}
  void add(std::uint32_t triangle, double value) {
    if (area[triangle] == 0.0) touched.push_back(triangle);
    area[triangle] += value;
  }
};

/// Image estimator: every hit pixel adds its solid angle (`pixel_omega`, row-major) to its
/// triangle.
void accumulate_image_row(RTCScene scene, const Camera& camera,
                          const std::vector<float>& pixel_omega, RowAccumulator& row);

/// Object estimator: exact solid angle of each triangle at `eye` times the fraction of its `grid`^2
/// stratified sample points that are not occluded from `eye`.
void accumulate_object_row(RTCScene scene, const Mesh& mesh, const Vec3& eye, int grid,
                           RowAccumulator& row);

}  // namespace vp
