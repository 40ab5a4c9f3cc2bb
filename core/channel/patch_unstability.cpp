#include "channel/patch_unstability.h"

#include "channel/clustered_channel.h"
#include "channel/viewpoint_measures.h"
#include "common/error.h"
#include "mesh/triangle_patches.h"

namespace vp {

std::vector<double> patch_unstability(const ChannelAnalysis& analysis,
                                      std::span<const double> triangle_areas,
                                      const std::vector<std::vector<std::uint32_t>>& edge_adjacency,
                                      std::size_t patches) {
  VP_CHECK(triangle_areas.size() == analysis.channel.triangle_count());
  const std::vector<std::uint32_t> patch_of =
      equal_area_patches(triangle_areas, edge_adjacency, patches);
  return unstability_sphere(cluster_polygons(analysis.channel, patch_of), analysis.sphere);
}

}  // namespace vp
