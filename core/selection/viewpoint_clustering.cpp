// Viewpoint clustering around the best views (thesis 4.1).
#include "selection/viewpoint_clustering.h"

#include <tbb/parallel_for.h>

#include "channel/viewpoint_measures.h"
#include "common/error.h"

namespace vp {

std::vector<std::uint32_t> cluster_viewpoints(const ViewpointChannel& channel,
                                              std::span<const std::uint32_t> selected) {
  VP_CHECK(!selected.empty());
  std::vector<std::uint32_t> cluster(channel.viewpoint_count(), 0);
  tbb::parallel_for(std::size_t{0}, cluster.size(), [&](std::size_t v) {
    double nearest = 0;
    for (std::uint32_t c = 0; c < selected.size(); ++c) {
      if (selected[c] == v) {  // a centroid belongs to its own cluster
        cluster[v] = c;
        return;
      }
      const double d = viewpoint_dissimilarity_js(channel, v, selected[c]);
      if (c == 0 || d < nearest) {
        nearest = d;
        cluster[v] = c;
      }
    }
  });
  return cluster;
}

}  // namespace vp
