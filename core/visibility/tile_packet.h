#pragma once
// The primary rays of the image estimator, one 4x4 pixel tile per coherent 16-ray packet. The
// estimator and the benchmark's bare Embree loop both trace through trace_tiles, so both cast
// exactly the same rays in the same order.
#include <embree3/rtcore.h>

#include <vector>

#include "visibility/camera.h"

namespace vp {

/// Side of the square pixel tile traced as one packet.
inline constexpr int kTileSide = 4;

/// A camera's pixel directions, which are separable: pixel_direction(camera, c, r) is
/// (forward + right * x(c)) + up * y(r). Both terms are kept per column and per row, so that a
/// ray's direction is one sum of table entries (the same doubles as pixel_direction).
class TileRays {
 public:
  explicit TileRays(const Camera& camera);

  /// Fills `packet` with the rays through the tile whose top-left pixel is (column, row): lane k
  /// is pixel (column + k % 4, row + k / 4). `valid[k]` is -1 for pixels inside the image, 0
  /// outside (those lanes get pixel (0, 0)'s ray). Hits are reset to none.
  void fill(int column, int row, RTCRayHit16& packet, int valid[16]) const;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  float eye_[3];
  int width_, height_;
  std::vector<double> across_[3];  ///< forward + right * x(c), per column
  std::vector<double> down_[3];    ///< up * y(r), per row
};

/// Traces the image tile by tile (row-major), one coherent packet per tile, and calls
/// on_packet(packet, column, row) with each traced packet and its tile's top-left pixel.
template <class OnPacket>
void trace_tiles(RTCScene scene, const TileRays& rays, OnPacket&& on_packet) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(64) RTCRayHit16 packet;
  alignas(64) int valid[16];
  for (int row = 0; row < rays.height(); row += kTileSide) {
    for (int column = 0; column < rays.width(); column += kTileSide) {
      rays.fill(column, row, packet, valid);
      rtcIntersect16(valid, scene, &context, &packet);
      on_packet(static_cast<const RTCRayHit16&>(packet), column, row);
    }
  }
}

}  // namespace vp
