#pragma once
// The least-score candidate of a greedy step, found by lazy evaluation: a candidate is scored
// exactly only while its lower bound could still beat the least score found so far.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>

namespace vp {

/// What one candidate is worth: a lower bound of its score, and the exact score.
struct CandidateScore {
  std::function<double(std::uint32_t)> lower_bound;  ///< <= exact (up to rounding); cheap
  std::function<double(std::uint32_t)> exact;        ///< called in parallel for distinct ids
};

/// The index in `candidates` of the least exact score, the first in `candidates` on ties: the same
/// as scoring every candidate. Candidates are scored in the order of their bounds, a few at a time
/// in parallel, until the next bound exceeds the least score found (by more than rounding).
/// candidates.size() if `candidates` is empty.
std::size_t least_score(std::span<const std::uint32_t> candidates, const CandidateScore& score);

/// The scores of a merge that has lower_bound(v) and with(v) (the exact score of adding v).
template <class Merge>
CandidateScore scores_of(Merge& merge) {
  return {[&merge](std::uint32_t v) { return merge.lower_bound(v); },
          [&merge](std::uint32_t v) { return merge.with(v); }};
}

}  // namespace vp
