// Merged viewpoints (3.5, 3.6) with an incremental I(v^,O): since sum_o w(o) = p(v^),
// I(v^,O) = sum_o (w/p^) log2(w/(p^ p(o))) = S/p^ - log2 p^ with S = sum_o w log2(w/p(o)),
// so adding a viewpoint only touches the triangles it sees.
#include <algorithm>
#include <cmath>

#include "channel/viewpoint_measures.h"
#include "common/error.h"

namespace vp {

namespace {

double weighted_log(double w, double p_o) {
  return w > 0 ? w * std::log2(w / p_o) : 0.0;
}

}  // namespace

double mutual_information_of_merge(double p, double log_sum) {
  return std::max(0.0, p > 0 ? log_sum / p - std::log2(p) : 0.0);  // (3.4) on (3.6)
}

MergedViewpoint empty_merge(std::size_t triangle_count) {
  MergedViewpoint merged;
  merged.weighted.assign(triangle_count, 0.0);
  merged.terms.assign(triangle_count, 0.0);
  return merged;
}

void merge_into(MergedViewpoint& merged, const ViewpointChannel& channel, std::size_t v) {
  VP_CHECK(merged.weighted.size() == channel.triangle_count() &&
           merged.terms.size() == channel.triangle_count() && v < channel.viewpoint_count());
  const double pv = channel.p_v[v];
  const auto tris = channel.conditional.row_triangles(v);
  const auto probs = channel.conditional.row_areas(v);
  for (std::size_t k = 0; k < tris.size(); ++k) {
    double& w = merged.weighted[tris[k]];
    double& term = merged.terms[tris[k]];
    merged.weighted_log_sum -= term;
    w += pv * probs[k];  // eq. (3.6), before dividing by p(v^)
    term = weighted_log(w, channel.p_o[tris[k]]);
    merged.weighted_log_sum += term;
  }
  merged.p += pv;  // eq. (3.5)
}

double merged_mutual_information(const MergedViewpoint& merged, const ViewpointChannel& channel) {
  VP_CHECK(merged.weighted.size() == channel.triangle_count());
  return mutual_information_of_merge(merged.p, merged.weighted_log_sum);
}

double merged_log_sum_with(const MergedViewpoint& merged, const ViewpointChannel& channel,
                           std::size_t v) {
  VP_CHECK(merged.weighted.size() == channel.triangle_count() &&
           merged.terms.size() == channel.triangle_count() && v < channel.viewpoint_count());
  const double pv = channel.p_v[v];
  const auto tris = channel.conditional.row_triangles(v);
  const auto probs = channel.conditional.row_areas(v);
  double log_sum = merged.weighted_log_sum;
  // One logarithm per triangle seen: the merge keeps each triangle's term as it stands.
  for (std::size_t k = 0; k < tris.size(); ++k) {
    const std::uint32_t o = tris[k];
    log_sum += weighted_log(merged.weighted[o] + pv * probs[k], channel.p_o[o]) - merged.terms[o];
  }
  return log_sum;
}

double merged_mutual_information_with(const MergedViewpoint& merged,
                                      const ViewpointChannel& channel, std::size_t v) {
  return mutual_information_of_merge(merged.p + channel.p_v[v],
                                     merged_log_sum_with(merged, channel, v));
}

double merged_log_sum_of_single_view(const ViewpointChannel& channel, std::size_t v, double vmi) {
  VP_CHECK(v < channel.viewpoint_count());
  const double pv = channel.p_v[v];
  if (!(pv > 0)) return 0.0;
  double mass = 0;
  for (const float p : channel.conditional.row_areas(v)) mass += p;
  // sum_o pv p(o|v) log2(pv p(o|v) / p(o)) = pv log2(pv) sum_o p(o|v) + pv I(v,O), eq. (3.4)
  return pv * (std::log2(pv) * mass + vmi);
}

}  // namespace vp
