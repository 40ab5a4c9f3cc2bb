// Greedy N best views (thesis 4.1), against p(O) or against an importance target p'(O) (5.4).
#include "selection/best_views.h"

#include <cmath>

#include <tbb/parallel_for.h>

#include "channel/viewpoint_measures.h"
#include "common/error.h"
#include "selection/least_score.h"
#include "selection/mutual_information_merge.h"

namespace vp {

namespace {

/// The merge scored by KL(p(O|v^) | p'(O)) over the polygons with p'(o) > 0, the EVMI (5.8).
/// With m(o) = sum p(v) p(o|v) over the merge and P = p(v^), the divergence is
/// (S - M log P) / P with S = sum m log(m/p') and M = sum m, so adding a view only touches its row.
/// What a view adds to S only grows as the merge does (m log(m/p') is convex in m) and what it adds
/// to M does not change, so the last ones found bound its divergence from below.
class TargetMerge {
 public:
  TargetMerge(const ViewpointChannel& channel, std::span<const double> target)
      : channel_(channel),
        target_(target),
        merged_(empty_merge(channel.triangle_count())),
        found_(channel.viewpoint_count()) {}

  /// The divergence of the merge plus v; keeps what v adds as its bound (parallel for distinct v).
  double with(std::size_t v) {
    found_[v] = delta(v);
    return divergence(sum_ + found_[v].sum, mass_ + found_[v].mass, merged_.p + channel_.p_v[v]);
  }
  /// A lower bound of with(v); with(v) must have been called once (on any earlier merge).
  double lower_bound(std::size_t v) const {
    return divergence(sum_ + found_[v].sum, mass_ + found_[v].mass, merged_.p + channel_.p_v[v]);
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
  std::vector<Delta> found_;  ///< #N what each view added when last scored
  double sum_ = 0;
  double mass_ = 0;
};

template <class Merge>
BestViewSelection greedy_selection(const ViewpointChannel& channel,
                                   const BestViewSettings& settings, Merge& merge,
                                   const std::vector<double>& single_view, double total) {
  BestViewSelection selection;
  selection.total = total;
  std::vector<std::uint32_t> candidates;  // unselected viewpoints that see the object, by id
  for (std::uint32_t v = 0; v < channel.viewpoint_count(); ++v) {
    if (channel.p_v[v] > 0) candidates.push_back(v);
  }
  const CandidateScore scores = scores_of(merge);
  while (selection.views.size() < settings.max_views && !candidates.empty()) {
    // The least I(v^,O) wins (lowest id on ties).
    const auto chosen =
        candidates.begin() + static_cast<std::ptrdiff_t>(least_score(candidates, scores));
    const std::uint32_t best = *chosen;
    candidates.erase(chosen);
    merge.add(best);
    const double merged = merge.value();
    const double ratio = total > 0 ? merged / total : 0.0;
    selection.views.push_back({best, single_view[best], merged, ratio});
    if (ratio < settings.ratio_threshold) break;
  }
  return selection;
}

}  // namespace

BestViewSelection select_best_views(const ViewpointChannel& channel,
                                    const BestViewSettings& settings) {
  const std::vector<double> vmi = all_viewpoint_mutual_information(channel);
  MutualInformationMerge merge(channel, vmi);
  return greedy_selection(channel, settings, merge, vmi, channel_mutual_information(channel, vmi));
}

BestViewSelection select_best_views(const ViewpointChannel& channel,
                                    const BestViewSettings& settings,
                                    std::span<const double> target) {
  VP_CHECK(target.size() == channel.triangle_count());
  // Single-view EVMI I'(v,O) is the divergence of a merge of v alone; I'(V,O) their p(v) average.
  // Scoring them on the empty merge also gives every view its first bound.
  TargetMerge merge(channel, target);
  std::vector<double> single_view(channel.viewpoint_count());
  tbb::parallel_for(std::size_t{0}, single_view.size(),
                    [&](std::size_t v) { single_view[v] = merge.with(v); });
  double total = 0;
  for (std::size_t v = 0; v < single_view.size(); ++v) total += channel.p_v[v] * single_view[v];
  return greedy_selection(channel, settings, merge, single_view, total);
}

}  // namespace vp
