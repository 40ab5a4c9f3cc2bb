#include "visibility/visibility.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "common/error.h"
#include "visibility/camera.h"
#include "visibility/embree_scene.h"
#include "visibility/estimators.h"

namespace vp {

namespace {

struct SparseRow {
  std::vector<std::uint32_t> triangles;
  std::vector<float> areas;
};

// Moves the accumulator's nonzero entries, in triangle order, into a sparse row and clears it.
SparseRow take_row(RowAccumulator& acc) {
  float* area = acc.area.data();
  const auto n = static_cast<std::uint32_t>(acc.area.size());
  std::size_t count = 0;
  for (std::uint32_t t = 0; t < n; ++t) count += area[t] > 0.0f;
  SparseRow row;  // sized exactly: growing it would copy (page faults showed in profiles)
  row.triangles.resize(count);
  row.areas.resize(count);
  std::size_t k = 0;
  for (std::uint32_t t = 0; t < n && k < count; ++t) {
    if (area[t] > 0.0f) {
      row.triangles[k] = t;
      row.areas[k] = area[t];
      area[t] = 0.0f;
      ++k;
    }
  }
  return row;
}

void validate_settings(const VisibilitySettings& s) {
  if (s.estimator == Estimator::image &&
      (s.width < 8 || s.height < 8 || s.width > 16384 || s.height > 16384)) {
    throw Error(ErrorCode::invalid_argument, "resolution must be within 8x8 .. 16384x16384");
  }
  if (s.estimator == Estimator::object && (s.object_samples < 1 || s.object_samples > 4096)) {
    throw Error(ErrorCode::invalid_argument, "object samples must be within 1..4096");
  }
}

}  // namespace

ProjectedAreas compute_projected_areas(const Mesh& mesh, const ViewpointSphere& sphere,
                                       const VisibilitySettings& settings,
                                       const ProgressCallback& progress) {
  validate_settings(settings);
  if (mesh.triangles.empty()) throw Error(ErrorCode::bad_input, "mesh has no triangles");
  const EmbreeScene scene(mesh);
  const std::size_t n = sphere.size();
  // Every camera has the same intrinsics, so one table of pixel solid angles serves all.
  const Camera reference =
      make_viewpoint_camera(sphere.positions.at(0), settings.width, settings.height);
  const std::vector<float> pixel_omega =
      settings.estimator == Estimator::image ? pixel_solid_angles(reference) : std::vector<float>{};
  const int grid = std::max(1, static_cast<int>(std::lround(std::sqrt(settings.object_samples))));
  const std::vector<std::uint32_t> order =
      settings.estimator == Estimator::object ? spatial_order(mesh) : std::vector<std::uint32_t>{};

  tbb::enumerable_thread_specific<RowAccumulator> accumulators(
      [&] { return RowAccumulator(mesh.triangles.size()); });
  std::vector<SparseRow> rows(n);
  std::atomic<std::size_t> done{0};
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, n, 1), [&](const tbb::blocked_range<std::size_t>& r) {
        set_flush_denormals();
        auto& acc = accumulators.local();
        for (std::size_t v = r.begin(); v < r.end(); ++v) {
          if (settings.estimator == Estimator::image) {
            const Camera camera =
                make_viewpoint_camera(sphere.positions[v], settings.width, settings.height);
            accumulate_image_row(scene.scene(), camera, pixel_omega, acc);
          } else {
            accumulate_object_row(scene.scene(), mesh, order, sphere.positions[v], grid, acc);
          }
          rows[v] = take_row(acc);
          const std::size_t finished = ++done;
          if (progress) progress(finished, n);
        }
      });

  ProjectedAreas out;
  out.triangle_count = mesh.triangles.size();
  out.view_solid_angle = image_solid_angle(reference);
  std::size_t total = 0;
  for (const auto& row : rows) total += row.triangles.size();
  out.triangles.reserve(total);
  out.areas.reserve(total);
  for (auto& row : rows) {
    append_row(out, row.triangles, row.areas);
    row = SparseRow{};  // free as we go: peak memory stays near one copy
  }
  return out;
}

}  // namespace vp
