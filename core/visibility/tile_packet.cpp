#include "visibility/tile_packet.h"

#include <limits>

namespace vp {

void fill_tile_packet(const Camera& camera, int column, int row, RTCRayHit16& packet,
                      int valid[16]) {
  const float ox = static_cast<float>(camera.eye.x), oy = static_cast<float>(camera.eye.y),
              oz = static_cast<float>(camera.eye.z);
  for (int lane = 0; lane < 16; ++lane) {
    const int r = row + lane / kTileSide, c = column + lane % kTileSide;
    const bool inside = r < camera.height && c < camera.width;
    valid[lane] = inside ? -1 : 0;
    const Vec3 d = pixel_direction(camera, inside ? c : 0, inside ? r : 0);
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
}

}  // namespace vp
