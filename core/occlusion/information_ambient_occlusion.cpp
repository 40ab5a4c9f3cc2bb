// Information-theoretic ambient occlusion (thesis 6.1) and viewpoint importance (6.2.1).
#include "occlusion/information_ambient_occlusion.h"

#include <algorithm>
#include <limits>

#include "channel/reversed_channel.h"
#include "common/error.h"

namespace vp {

std::vector<double> ambient_occlusion_from_information(std::span<const double> pmi,
                                                       std::span<const double> p_o) {
  VP_CHECK(pmi.size() == p_o.size());
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  for (std::size_t o = 0; o < pmi.size(); ++o) {
    if (p_o[o] <= 0) continue;
    low = std::min(low, pmi[o]);
    high = std::max(high, pmi[o]);
  }
  std::vector<double> occlusion(pmi.size(), 0.0);
  const double range = high - low;
  for (std::size_t o = 0; o < pmi.size(); ++o) {
    if (p_o[o] <= 0) continue;  // seen from no viewpoint: fully occluded
    occlusion[o] = range > 0 ? 1.0 - (pmi[o] - low) / range : 1.0;
  }
  return occlusion;
}

std::vector<double> information_ambient_occlusion(const ViewpointChannel& channel) {
  return ambient_occlusion_from_information(polygonal_mutual_information(channel), channel.p_o);
}

std::vector<double> view_importance(std::size_t viewpoint_count,
                                    std::span<const std::uint32_t> views, double rest) {
  std::vector<double> importance(viewpoint_count, rest);
  for (const std::uint32_t v : views) {
    VP_CHECK(v < viewpoint_count);
    importance[v] = 1.0;
  }
  return importance;
}

}  // namespace vp
