#pragma once
// The unstability sphere of the descriptor and of `viewpoint analyze`: U(v) (3.10) on the channel
// V -> O^ of equal-area patches of the surface (channel/clustered_channel.h), per squared
// neighbour angle (spacing_normalized_unstability). On the polygons themselves D (3.8) of a dense
// mesh is dominated by the image estimator's noise (a triangle of a few pixels is counted or
// not), which grows with the triangle count; patches of the same share of the surface make it the
// same measure for any tessellation of the shape, and the spacing removes the icosphere's layout.
#include <cstdint>
#include <span>
#include <vector>

#include "channel/channel_analysis.h"

namespace vp {

/// About this many patches (mesh/triangle_patches.h).
inline constexpr std::size_t unstability_patch_count = 500;

/// #N values of U(v). `triangle_areas` (mesh.h) and `edge_adjacency` (mesh/adjacency.h) of the
/// mesh the channel of `analysis` was computed on.
std::vector<double> patch_unstability(const ChannelAnalysis& analysis,
                                      std::span<const double> triangle_areas,
                                      const std::vector<std::vector<std::uint32_t>>& edge_adjacency,
                                      std::size_t patches = unstability_patch_count);

}  // namespace vp
