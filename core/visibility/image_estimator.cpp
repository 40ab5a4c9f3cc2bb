#include <algorithm>
#include <cstdint>
#include <limits>

#include "visibility/estimators.h"

namespace vp {

void accumulate_image_row(RTCScene scene, const Camera& camera,
                          const std::vector<float>& pixel_omega, RowAccumulator& row) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(64) RTCRayHit16 packet;
  alignas(64) int valid[16];
  int pixel_of_lane[16];
  // The hits of one packet are added while the next packet is traced: their accumulator lines are
  // prefetched first, so the misses overlap Embree's traversal instead of stalling on each add.
  std::uint32_t pending_triangle[16];
  float pending_value[16];
  int pending = 0;
  const float ox = static_cast<float>(camera.eye.x), oy = static_cast<float>(camera.eye.y),
              oz = static_cast<float>(camera.eye.z);
  // 4x4 pixel tiles: one coherent packet each.
  for (int tile_row = 0; tile_row < camera.height; tile_row += 4) {
    for (int tile_col = 0; tile_col < camera.width; tile_col += 4) {
      for (int lane = 0; lane < 16; ++lane) {
        const int row_index = tile_row + lane / 4;
        const int column = tile_col + lane % 4;
        const bool inside = row_index < camera.height && column < camera.width;
        valid[lane] = inside ? -1 : 0;
        pixel_of_lane[lane] = inside ? row_index * camera.width + column : 0;
        const Vec3 d = pixel_direction(camera, inside ? column : 0, inside ? row_index : 0);
        packet.ray.org_x[lane] = ox;
        packet.ray.org_y[lane] = oy;
        packet.ray.org_z[lane] = oz;
        packet.ray.dir_x[lane] = static_cast<float>(d.x);
        packet.ray.dir_y[lane] = static_cast<float>(d.y);
        packet.ray.dir_z[lane] = static_cast<float>(d.z);
        packet.ray.tnear[lane] = 0.0f;
        packet.ray.tfar[lane] = std::numeric_limits<float>::infinity();
        packet.ray.time[lane] = 0.0f;
        packet.ray.mask[lane] = 0xFFFFFFFFu;
        packet.ray.id[lane] = static_cast<unsigned>(lane);
        packet.ray.flags[lane] = 0;
        packet.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
      }
      rtcIntersect16(valid, scene, &context, &packet);
      for (int k = 0; k < pending; ++k) row.add(pending_triangle[k], pending_value[k]);
      pending = 0;
      for (int lane = 0; lane < 16; ++lane) {
        if (valid[lane] && packet.hit.geomID[lane] != RTC_INVALID_GEOMETRY_ID) {
          const std::uint32_t triangle = packet.hit.primID[lane];
          const float value = pixel_omega[pixel_of_lane[lane]];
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
  }
  for (int k = 0; k < pending; ++k) row.add(pending_triangle[k], pending_value[k]);
}

}  // namespace vp
