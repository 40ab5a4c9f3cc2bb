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

/// Dense per-thread accumulator over triangles, reused across viewpoints. A flag per cache line of
/// `area` marks the lines a viewpoint touched, so reading a row out scans only those (a view of a
/// 1M-triangle mesh touches about a tenth of them) instead of the whole array; float halves the
/// hot array.
struct RowAccumulator {
  static constexpr unsigned kLineShift = 4;  ///< 16 floats: one 64-byte cache line
  std::vector<float> area;                   ///< #F projected areas of the current viewpoint
  std::vector<std::uint8_t> touched;         ///< one flag per line of `area`
  std::size_t additions = 0;                 ///< bounds the row's size

  explicit RowAccumulator(std::size_t triangle_count)
      : area(triangle_count, 0.0f), touched((triangle_count >> kLineShift) + 1, 0) {}
  void add(std::uint32_t triangle, double value) {
    area[triangle] += static_cast<float>(value);
    touched[triangle >> kLineShift] = 1;
    ++additions;
  }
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
