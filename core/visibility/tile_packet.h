#pragma once
// The primary rays of the image estimator, one 4x4 pixel tile per coherent 16-ray packet. Shared by
// the estimator and the benchmark's bare Embree loop, so both cast exactly the same rays.
#include <embree3/rtcore.h>

#include "visibility/camera.h"

namespace vp {

/// Side of the square pixel tile traced as one packet.
inline constexpr int kTileSide = 4;

/// Fills `packet` with the rays through the tile whose top-left pixel is (column, row): lane k is
/// pixel (column + k % 4, row + k / 4). `valid[k]` is -1 for pixels inside the image, 0 outside.
/// Hits are reset to none.
void fill_tile_packet(const Camera& camera, int column, int row, RTCRayHit16& packet,
                      int valid[16]);

}  // namespace vp
