#pragma once
// A growing merged viewpoint v^ (thesis 3.5, 3.6) scored by I(v^,O) (3.4), for the greedy best
// views (4.1) and the exploratory tour (4.2.2), with a lower bound of every viewpoint's score.
#include <cstddef>
#include <span>
#include <vector>

#include "channel/channel.h"
#include "channel/viewpoint_measures.h"

namespace vp {

/// The merge, and for every viewpoint v a lower bound of what adding v would add to the merge's
/// S = sum_o w(o) log2(w(o)/p(o)) (I(v^,O) = S/p(v^) - log2 p(v^)). That increase is the sum over
/// v's triangles of f(w + p(v) p(o|v)) - f(w) with f(x) = x log2(x/p(o)) convex, so it only grows
/// as the merge does (w only grows): the increase found at any earlier step, or on the empty merge,
/// bounds every later one from below.
class MutualInformationMerge {
 public:
  /// An empty merge; `vmi` I(v,O) of every viewpoint (3.4), for the bounds of the empty merge.
  MutualInformationMerge(const ViewpointChannel& channel, std::span<const double> vmi);

  /// I(v^,O) of the merge plus v (merged_mutual_information_with); keeps the increase as v's
  /// bound. Safe to call in parallel for distinct v.
  double with(std::size_t v);
  /// A lower bound of with(v), from the increase last found for v.
  double lower_bound(std::size_t v) const;
  /// Adds v to the merge (3.5, 3.6).
  void add(std::size_t v);
  /// I(v^,O) of the merge.
  double value() const;

 private:
  const ViewpointChannel& channel_;
  MergedViewpoint merged_;
  std::vector<double> increase_;  ///< #N lower bounds of what each viewpoint adds to S
};

}  // namespace vp
