#include <cstdint>

#include "visibility/estimators.h"
#include "visibility/tile_packet.h"

namespace vp {

void accumulate_image_row(RTCScene scene, const Camera& camera,
                          const std::vector<float>& pixel_omega, RowAccumulator& row) {
  // The hits of one packet are added while the next packet is traced: their accumulator lines are
  // prefetched first, so the misses overlap Embree's traversal instead of stalling on each add.
  // Runs of lanes on one triangle (neighbouring pixels often share one) become one addition. The
  // lane loop has no data-dependent branch: whether a lane starts a run is not predictable.
  constexpr std::uint32_t kNone = RTC_INVALID_GEOMETRY_ID;
  // Slot 0 receives the "no triangle yet" run that the first hit closes; runs are [1, runs).
  std::uint32_t run_triangle[17];
  float run_value[17];
  std::size_t runs = 0;
  const auto add_runs = [&] {
    for (std::size_t k = 1; k < runs; ++k) row.add(run_triangle[k], run_value[k]);
  };
  trace_tiles(scene, TileRays(camera), [&](const RTCRayHit16& packet, int column, int tile_row) {
    add_runs();
    std::uint32_t current = kNone;
    float sum = 0.0f;
    runs = 0;
    for (int lane = 0; lane < 16; ++lane) {
      // Lanes that missed (and lanes outside the image, which are never hit) change nothing.
      const bool hit = packet.hit.geomID[lane] != kNone;
      const std::uint32_t triangle = hit ? packet.hit.primID[lane] : current;
      const int pixel =
          hit ? (tile_row + lane / kTileSide) * camera.width + column + lane % kTileSide : 0;
      const float value = hit ? pixel_omega[static_cast<std::size_t>(pixel)] : 0.0f;
      const bool starts_run = triangle != current;
      run_triangle[runs] = current;  // the run so far, kept only if a new one starts
      run_value[runs] = sum;
      runs += starts_run;
      sum = starts_run ? value : sum + value;
      current = triangle;
    }
    run_triangle[runs] = current;
    run_value[runs] = sum;
    runs += current != kNone;
    for (std::size_t k = 1; k < runs; ++k) __builtin_prefetch(row.area.data() + run_triangle[k], 1);
  });
  add_runs();
}

}  // namespace vp
