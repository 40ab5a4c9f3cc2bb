#include "visibility/tile_packet.h"

#include <limits>

namespace vp {

TileRays::TileRays(const Camera& camera)
    : eye_{static_cast<float>(camera.eye.x), static_cast<float>(camera.eye.y),
           static_cast<float>(camera.eye.z)},
      width_(camera.width),
      height_(camera.height) {
  for (int axis = 0; axis < 3; ++axis) {
    across_[axis].resize(static_cast<std::size_t>(width_));
    down_[axis].resize(static_cast<std::size_t>(height_));
  }
  // The terms of pixel_direction, in its order of operations.
  for (int c = 0; c < width_; ++c) {
    const Vec3 a =
        camera.forward + camera.right * ((c + 0.5 - 0.5 * camera.width) * camera.pixel_size);
    across_[0][c] = a.x;
    across_[1][c] = a.y;
    across_[2][c] = a.z;
  }
  for (int r = 0; r < height_; ++r) {
    const Vec3 d = camera.up * ((0.5 * camera.height - r - 0.5) * camera.pixel_size);
    down_[0][r] = d.x;
    down_[1][r] = d.y;
    down_[2][r] = d.z;
  }
}

void TileRays::fill(int column, int row, RTCRayHit16& packet, int valid[16]) const {
  float* const dir[3] = {packet.ray.dir_x, packet.ray.dir_y, packet.ray.dir_z};
  if (column + kTileSide <= width_ && row + kTileSide <= height_) {
    // Inside the image (every tile, when the size is a multiple of 4): four columns in a row.
    for (int axis = 0; axis < 3; ++axis) {
      const double* across = across_[axis].data() + column;
      for (int i = 0; i < kTileSide; ++i) {
        const double down = down_[axis][static_cast<std::size_t>(row + i)];
        for (int j = 0; j < kTileSide; ++j)
          dir[axis][kTileSide * i + j] = static_cast<float>(across[j] + down);
      }
    }
    for (int lane = 0; lane < 16; ++lane) valid[lane] = -1;
  } else {
    for (int lane = 0; lane < 16; ++lane) {
      const int r = row + lane / kTileSide, c = column + lane % kTileSide;
      const bool inside = r < height_ && c < width_;
      valid[lane] = inside ? -1 : 0;
      const std::size_t rc = inside ? static_cast<std::size_t>(c) : 0;
      const std::size_t rr = inside ? static_cast<std::size_t>(r) : 0;
      for (int axis = 0; axis < 3; ++axis)
        dir[axis][lane] = static_cast<float>(across_[axis][rc] + down_[axis][rr]);
    }
  }
  for (int lane = 0; lane < 16; ++lane) {
    packet.ray.org_x[lane] = eye_[0];
    packet.ray.org_y[lane] = eye_[1];
    packet.ray.org_z[lane] = eye_[2];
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
