#pragma once
// The two estimators of a(o,v), one viewpoint at a time, each filling a dense per-thread
// accumulator.
#include <cstdint>
#include <span>
#include <vector>

#include "mesh/mesh.h"
#include "visibility/camera.h"
#include "visibility/embree_scene.h"

namespace vp {

/// Dense per-thread accumulator over triangles, reused across viewpoints. Rows are read out by one
/// sequential scan, which is cheaper than keeping and sorting a list of touched ids (measured: the
/// sort cost ~13% of the channel time at 60k triangles) and keeps the hot array half the size in
/// float.
struct RowAccumulator {
  std::vector<float> area;  ///< #F projected areas of the current viewpoint

  explicit RowAccumulator(std::size_t triangle_count) : area(triangle_count, 0.0f) {}
  void add(std::uint32_t triangle, double value) { area[triangle] += static_cast<float>(value); }
};

/// Image estimator: every hit pixel adds its solid angle (`pixel_omega`, row-major) to its
/// triangle.
void accumulate_image_row(RTCScene scene, const Camera& camera,
                          const std::vector<float>& pixel_omega, RowAccumulator& row);

/// Triangle ids in Z-order of their centroids: occlusion rays cast in this order are coherent.
std::vector<std::uint32_t> spatial_order(const Mesh& mesh);

/// Object estimator: exact solid angle of each triangle at `eye` times the fraction of its `grid`^2
/// stratified sample points that are not occluded from `eye`, triangles visited in `order`.
void accumulate_object_row(RTCScene scene, const Mesh& mesh, std::span<const std::uint32_t> order,
                           const Vec3& eye, int grid, RowAccumulator& row);

}  // namespace vp
