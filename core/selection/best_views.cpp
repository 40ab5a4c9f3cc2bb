// Greedy N best views (thesis 4.1), against p(O) or against an importance target p'(O) (5.4).
#include "selection/best_views.h"

#include <cmath>
#include <limits>

#include <tbb/parallel_for.h>

#include "channel/viewpoint_measures.h"
#include "common/error.h"

namespace vp {

namespace {

/// The merge of the views selected so far, scored by I(v^,O) against p(O) (3.4 on 3.6).
class MutualInformationMerge {
 public:
  explicit MutualInformationMerge(const ViewpointChannel& channel)
      : channel_(channel), merged_(empty_merge(channel.triangle_count())) {}
  double with(std::size_t v) const { return merged_mutual_information_with(merged_, channel_, v); }
  void add(std::size_t v) { merge_into(merged_, channel_, v); }
  double value() const { return merged_mutual_information(merged_, channel_); }

 private:
  const ViewpointChannel& channel_;
  MergedViewpoint merged_;
};

/// The merge scored by KL(p(O|v^) | p'(O)) over the polygons with p'(o) > 0, the EVMI (5.8).
/// With m(o) = sum p(v) p(o|v) over the merge and P = p(v^), the divergence is
/// (S - M log P) / P with S = sum m log(m/p') and M = sum m, so adding a view only touches its row.
class TargetMerge {
 public:
  TargetMerge(const ViewpointChannel& channel, std::span<const double> target)
      : channel_(channel), target_(target), merged_(empty_merge(channel.triangle_count())) {}

  double with(std::size_t v) const {
    const Delta d = delta(v);
    return divergence(sum_ + d.sum, mass_ + d.mass, merged_.p + channel_.p_v[v]);
  }
  void add(std::size_t v) {
    const Delta d = delta(v);
    sum_ += d.sum;
    mass_ += d.mass;
    merge_into(merged_, channel_, v);
  }
  double value() const { return divergence(sum_, mass_, merged_.p); }

 private:
  struct Delta {
    double sum = 0;
    double mass = 0;
  };

  Delta delta(std::size_t v) const {
    Delta d;
    const double p_v = channel_.p_v[v];
    const auto triangles = channel_.conditional.row_triangles(v);
    const auto probabilities = channel_.conditional.row_areas(v);
    for (std::size_t k = 0; k < triangles.size(); ++k) {
      const std::uint32_t o = triangles[k];
      const double t = target_[o];
      if (t <= 0) continue;
      const double before = merged_.weighted[o];
      const double added = p_v * probabilities[k];
      const double after = before + added;
      d.sum += after * std::log2(after / t) - (before > 0 ? before * std::log2(before / t) : 0.0);
      d.mass += added;
    }
    return d;
  }

  static double divergence(double sum, double mass, double p) {
    return p > 0 ? (sum - mass * std::log2(p)) / p : 0.0;
  }

  const ViewpointChannel& channel_;
  std::span<const double> target_;
  MergedViewpoint merged_;
  double sum_ = 0;
  double mass_ = 0;
};

template <class Merge>
BestViewSelection greedy_selection(const ViewpointChannel& channel,
                                   const BestViewSettings& settings, Merge& merge,
                                   const std::vector<double>& single_view, double total) {
  const std::size_t count = channel.viewpoint_count();
  BestViewSelection selection;
  selection.total = total;
  std::vector<char> selected(count, 0);
  std::vector<double> score(count);
  while (selection.views.size() < settings.max_views) {
    // Score every candidate merge in parallel; the least I(v^,O) wins (lowest id on ties).
    tbb::parallel_for(std::size_t{0}, count, [&](std::size_t v) {
      score[v] = selected[v] || channel.p_v[v] <= 0 ? std::numeric_limits<double>::infinity()
                                                    : merge.with(v);
    });
    std::size_t best = count;
    for (std::size_t v = 0; v < count; ++v) {
      if (std::isfinite(score[v]) && (best == count || score[v] < score[best])) best = v;
    }
    if (best == count) break;  // every viewpoint that sees the object is selected
    merge.add(best);
    selected[best] = 1;
    const double merged = merge.value();
    const double ratio = total > 0 ? merged / total : 0.0;
    selection.views.push_back({static_cast<std::uint32_t>(best), single_view[best], merged, ratio});
    if (ratio < settings.ratio_threshold) break;
  }
  return selection;
}

}  // namespace

BestViewSelection select_best_views(const ViewpointChannel& channel,
                                    const BestViewSettings& settings) {
  MutualInformationMerge merge(channel);
  return greedy_selection(channel, settings, merge, all_viewpoint_mutual_information(channel),
                          channel_totals(channel).I_VO);
}

BestViewSelection select_best_views(const ViewpointChannel& channel,
                                    const BestViewSettings& settings,
                                    std::span<const double> target) {
  VP_CHECK(target.size() == channel.triangle_count());
  // Single-view EVMI I'(v,O) is the divergence of a merge of v alone; I'(V,O) their p(v) average.
  const TargetMerge empty(channel, target);
  std::vector<double> single_view(channel.viewpoint_count());
  tbb::parallel_for(std::size_t{0}, single_view.size(),
                    [&](std::size_t v) { single_view[v] = empty.with(v); });
  double total = 0;
  for (std::size_t v = 0; v < single_view.size(); ++v) total += channel.p_v[v] * single_view[v];
  TargetMerge merge(channel, target);
  return greedy_selection(channel, settings, merge, single_view, total);
}

}  // namespace vp
