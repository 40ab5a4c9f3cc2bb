#pragma once
// Object exploration (thesis 4.2): camera paths over the viewpoint sphere that step only between
// icosphere neighbours and never visit a viewpoint twice.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "channel/channel.h"
#include "sphere/viewpoint_sphere.h"

namespace vp {

struct Tour {
  std::vector<std::uint32_t> path;  ///< viewpoint ids; consecutive ids are icosphere neighbours
  std::vector<double> ratio;        ///< VMI-ratio I(v^,O)/I(V,O) of the merge of path[0..k]
};

/// Guided tour (4.2.1): from the best view through the other best views. The next target is the
/// remaining best view nearest (by JS divergence, eq. 3.9) to the last one reached; each step goes
/// to an unvisited neighbour on a shortest path to the target, choosing among those the one with
/// the least JS divergence to it. A target that can no longer be reached without repeating a
/// viewpoint is skipped. `best_views` ids in selection order, best first (not empty).
Tour guided_tour(const ViewpointChannel& channel, const ViewpointSphere& sphere,
                 std::span<const std::uint32_t> best_views);

struct ExploratoryTourSettings {
  double ratio_threshold = 0.1;  ///< stop once the visited views' VMI-ratio is below this
  std::size_t max_steps = 0;     ///< at most this many viewpoints (0: no limit)
};

/// Exploratory tour (4.2.2): starts at the best view (minimum I(v,O)) and moves to the unvisited
/// neighbour whose merge with all visited viewpoints has the least I(v^,O), i.e. the most novel
/// one, until the VMI-ratio falls below the threshold or every neighbour has been visited.
Tour exploratory_tour(const ViewpointChannel& channel, const ViewpointSphere& sphere,
                      const ExploratoryTourSettings& settings);

}  // namespace vp
