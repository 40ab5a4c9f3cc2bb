#pragma once
// The channel V -> O^ of a clustering O^ of the polygons (thesis 3.2): p(o^|v) is the sum of
// p(o|v) over the polygons of cluster o^, p(V) is kept, and p(O^) = sum_v p(v) p(O^|v) (3.1). By
// the data processing inequality (2.4), I(V,O^) <= I(V,O).
#include <cstdint>
#include <span>

#include "channel/channel.h"

namespace vp {

/// The clustered channel. `cluster_of` gives each polygon's cluster (#F ids 0..P-1, every id used
/// or not); throws invalid_argument when its size is not the channel's #F.
ViewpointChannel cluster_polygons(const ViewpointChannel& channel,
                                  std::span<const std::uint32_t> cluster_of);

}  // namespace vp
