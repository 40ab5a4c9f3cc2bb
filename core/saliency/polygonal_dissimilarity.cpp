// Polygonal dissimilarity between two triangles (thesis 5.2), in its two equal forms.
#include <vector>

#include "channel/information.h"
#include "channel/reversed_channel.h"
#include "saliency/mesh_saliency.h"

namespace vp {

namespace {

/// The merge weights p(oi)/p(ô), p(oj)/p(ô) of eq. (5.4); nullopt-like {0,0} when both are unseen.
struct MergeWeights {
  double wi = 0;
  double wj = 0;
};

MergeWeights merge_weights(const ViewpointChannel& channel, std::uint32_t oi, std::uint32_t oj) {
  const double merged = channel.p_o[oi] + channel.p_o[oj];
  if (merged <= 0) return {};
  return {channel.p_o[oi] / merged, channel.p_o[oj] / merged};
}

}  // namespace

double polygonal_dissimilarity(const ViewpointChannel& channel, std::uint32_t oi,
                               std::uint32_t oj) {
  const MergeWeights w = merge_weights(channel, oi, oj);
  if (w.wi == 0 || w.wj == 0) return 0;  // an unseen polygon adds nothing to the merge
  const std::vector<double> vi = viewpoint_given_polygon(channel, oi);
  const std::vector<double> vj = viewpoint_given_polygon(channel, oj);
  std::vector<double> merged(vi.size());
  for (std::size_t v = 0; v < vi.size(); ++v) merged[v] = w.wi * vi[v] + w.wj * vj[v];
  // I(o,V) = KL(p(V|o) | p(V)), eq. (5.2).
  return w.wi * kl_divergence(vi, channel.p_v) + w.wj * kl_divergence(vj, channel.p_v) -
         kl_divergence(merged, channel.p_v);
}

double polygonal_dissimilarity_js(const ViewpointChannel& channel, std::uint32_t oi,
                                  std::uint32_t oj) {
  const MergeWeights w = merge_weights(channel, oi, oj);
  if (w.wi == 0 || w.wj == 0) return 0;
  return jensen_shannon(w.wi, viewpoint_given_polygon(channel, oi), w.wj,
                        viewpoint_given_polygon(channel, oj));
}

}  // namespace vp
