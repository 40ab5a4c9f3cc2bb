// The growing merge of the greedy selections, with lower bounds of every viewpoint's score.
#include "selection/mutual_information_merge.h"

#include "common/error.h"

namespace vp {

MutualInformationMerge::MutualInformationMerge(const ViewpointChannel& channel,
                                               std::span<const double> vmi)
    : channel_(channel),
      merged_(empty_merge(channel.triangle_count())),
      increase_(channel.viewpoint_count()) {
  VP_CHECK(vmi.size() == channel.viewpoint_count());
  for (std::size_t v = 0; v < increase_.size(); ++v) {
    increase_[v] = merged_log_sum_of_single_view(channel, v, vmi[v]);
  }
}

double MutualInformationMerge::with(std::size_t v) {
  const double log_sum = merged_log_sum_with(merged_, channel_, v);
  increase_[v] = log_sum - merged_.weighted_log_sum;
  return mutual_information_of_merge(merged_.p + channel_.p_v[v], log_sum);
}

double MutualInformationMerge::lower_bound(std::size_t v) const {
  return mutual_information_of_merge(merged_.p + channel_.p_v[v],
                                     merged_.weighted_log_sum + increase_[v]);
}

void MutualInformationMerge::add(std::size_t v) {
  merge_into(merged_, channel_, v);
}

double MutualInformationMerge::value() const {
  return merged_mutual_information(merged_, channel_);
}

}  // namespace vp
