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
#include "visibility/row_arena.h"
#include "visibility/row_compaction.h"

namespace vp {

namespace {

// Moves the accumulator's nonzero entries, in triangle order, into the arena and clears it. One
// pass over each run of touched lines, written straight into room that bounds the row's size.
RowSlice take_row(RowAccumulator& acc, RowArena& arena) {
  const std::size_t capacity = std::min(acc.additions, acc.area.size());
  const RowSlice out = arena.reserve(capacity + kCompactionSlack);
  const std::size_t n = acc.area.size();
  const std::size_t lines = acc.touched.size();
  std::size_t k = 0;
  for (std::size_t line = 0; line < lines;) {
    if (!acc.touched[line]) {
      ++line;
      continue;
    }
    const std::size_t first = line;
    while (line < lines && acc.touched[line]) acc.touched[line++] = 0;
    k += compact_nonzeros(acc.area.data(), first << RowAccumulator::kLineShift,
                          std::min(n, line << RowAccumulator::kLineShift), out.triangles + k,
                          out.areas + k);
  }
  acc.additions = 0;
  return arena.commit(k);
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
  tbb::enumerable_thread_specific<RowArena> arenas;
  std::vector<RowSlice> rows(n);
  std::atomic<std::size_t> done{0};
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, n, 1), [&](const tbb::blocked_range<std::size_t>& r) {
        const FlushDenormals flush_denormals;
        auto& acc = accumulators.local();
        auto& arena = arenas.local();
        for (std::size_t v = r.begin(); v < r.end(); ++v) {
          if (settings.estimator == Estimator::image) {
            const Camera camera =
                make_viewpoint_camera(sphere.positions[v], settings.width, settings.height);
            accumulate_image_row(scene.scene(), camera, pixel_omega, acc);
          } else {
            accumulate_object_row(scene.scene(), mesh, order, sphere.positions[v], grid, acc);
          }
          rows[v] = take_row(acc, arena);
          const std::size_t finished = ++done;
          if (progress) progress(finished, n);
        }
      });

  std::vector<RowArena> storage;
  for (auto& arena : arenas) storage.push_back(std::move(arena));
  ProjectedAreas out(mesh.triangles.size(), std::move(rows), std::move(storage));
  out.view_solid_angle = image_solid_angle(reference);
  return out;
}

}  // namespace vp
