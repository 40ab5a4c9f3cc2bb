#pragma once
// Clustering of the viewpoint sphere around the selected views (thesis 4.1).
#include <cstdint>
#include <span>
#include <vector>

#include "channel/channel.h"

namespace vp {

/// Assigns every viewpoint to the selected view nearest to it by viewpoint dissimilarity, the JS
/// divergence of eq. (3.9). Returns #N indices into `selected` (each selected view is its own
/// cluster's centroid). `selected` must not be empty.
std::vector<std::uint32_t> cluster_viewpoints(const ViewpointChannel& channel,
                                              std::span<const std::uint32_t> selected);

}  // namespace vp
