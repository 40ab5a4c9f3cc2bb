#pragma once
// Selection of the N best views (thesis 4.1): greedy merging of viewpoints so that the merged
// ("virtual") viewpoint v^ has the least mutual information I(v^,O) with the object, i.e. the
// merged view sees the polygons as the whole sphere of viewpoints sees them.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "channel/channel.h"

namespace vp {

struct BestViewSettings {
  std::size_t max_views = 6;     ///< stop after this many views
  double ratio_threshold = 0.0;  ///< stop once I(v^,O)/I(V,O) < threshold (0: count only)
};

struct SelectedView {
  std::uint32_t id = 0;
  double vmi = 0;         ///< I(v,O) of the view alone, eq. (3.4) (I'(v,O) of (5.8) with a target)
  double vmi_merged = 0;  ///< I(v^,O) of the merge of this and every earlier view, (3.4) on (3.6)
  double ratio = 0;       ///< VMI-ratio I(v^,O)/I(V,O) (4.1): information still to capture
};

struct BestViewSelection {
  std::vector<SelectedView> views;  ///< in selection order; views[0] is the best single view
  double total = 0;                 ///< I(V,O) (or I'(V,O) = sum_v p(v) I'(v,O) with a target)
};

/// Greedy N best views (4.1): each step adds the viewpoint that minimizes I(v^,O). Viewpoints with
/// p(v) = 0 are never selected.
BestViewSelection select_best_views(const ViewpointChannel& channel,
                                    const BestViewSettings& settings);

/// The same selection against a target distribution p'(O) in place of p(O): with the
/// importance-weighted target of (5.9) this is the saliency-driven selection of 5.4, minimizing the
/// EVMI I'(v^,O) of (5.8). Polygons with p'(o) = 0 are left out. `target` #F values summing to 1.
BestViewSelection select_best_views(const ViewpointChannel& channel,
                                    const BestViewSettings& settings,
                                    std::span<const double> target);

}  // namespace vp
