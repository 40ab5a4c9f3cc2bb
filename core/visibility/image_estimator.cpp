#include <cstdint>

#include "visibility/estimators.h"
#include "visibility/tile_packet.h"

namespace vp {

void accumulate_image_row(RTCScene scene, const Camera& camera,
                          const std::vector<float>& pixel_omega, RowAccumulator& row) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(64) RTCRayHit16 packet;
  alignas(64) int valid[16];
  // The hits of one packet are added while the next packet is traced: their accumulator lines are
  // prefetched first, so the misses overlap Embree's traversal instead of stalling on each add.
  std::uint32_t pending_triangle[16];
  float pending_value[16];
  int pending = 0;
  for (int tile_row = 0; tile_row < camera.height; tile_row += kTileSide) {
    for (int tile_col = 0; tile_col < camera.width; tile_col += kTileSide) {
      fill_tile_packet(camera, tile_col, tile_row, packet, valid);
      rtcIntersect16(valid, scene, &context, &packet);
      for (int k = 0; k < pending; ++k) row.add(pending_triangle[k], pending_value[k]);
      pending = 0;
      for (int lane = 0; lane < 16; ++lane) {
        if (!valid[lane] || packet.hit.geomID[lane] == RTC_INVALID_GEOMETRY_ID) continue;
        const std::uint32_t triangle = packet.hit.primID[lane];
        const int pixel =
            (tile_row + lane / kTileSide) * camera.width + tile_col + lane % kTileSide;
        const float value = pixel_omega[static_cast<std::size_t>(pixel)];
        if (pending > 0 && pending_triangle[pending - 1] == triangle) {
          pending_value[pending - 1] += value;  // neighbouring pixels often share a triangle
          continue;
        }
        __builtin_prefetch(row.area.data() + triangle, 1);
        pending_triangle[pending] = triangle;
        pending_value[pending] = value;
        ++pending;
      }
    }
  }
  for (int k = 0; k < pending; ++k) row.add(pending_triangle[k], pending_value[k]);
}

}  // namespace vp
