// Lazy evaluation of a greedy step's candidates (the exact least score, fewer exact scores).
#include "selection/least_score.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include <tbb/info.h>
#include <tbb/parallel_for.h>

namespace vp {

namespace {

/// A bound above this cannot beat `least`: the bounds and the scores are sums of up to ~1e6 terms
/// each, whose rounding stays far below this margin.
double cutoff_above(double least) {
  return least + 1e-7 * (1.0 + std::abs(least));
}

/// The candidates' indices by ascending bound (by index among equal bounds).
std::vector<std::size_t> by_bound(const std::vector<double>& bounds) {
  std::vector<std::size_t> order(bounds.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return bounds[a] < bounds[b]; });
  return order;
}

/// Whether the exact score at index `i` beats the best so far (`best` == count: none yet).
bool beats(const std::vector<double>& exact, std::size_t i, std::size_t best, std::size_t count) {
  return best == count || exact[i] < exact[best] || (exact[i] == exact[best] && i < best);
}

}  // namespace

std::size_t least_score(std::span<const std::uint32_t> candidates, const CandidateScore& score) {
  const std::size_t count = candidates.size();
  std::vector<double> bounds(count);
  for (std::size_t i = 0; i < count; ++i) bounds[i] = score.lower_bound(candidates[i]);
  const std::vector<std::size_t> order = by_bound(bounds);
  std::vector<double> exact(count, std::numeric_limits<double>::infinity());
  std::vector<char> scored(count, 0);
  const std::size_t batch =
      2 * static_cast<std::size_t>(std::max(1, tbb::info::default_concurrency()));
  std::size_t best = count;
  for (std::size_t start = 0; start < count; start += batch) {
    const double cutoff =
        best == count ? std::numeric_limits<double>::infinity() : cutoff_above(exact[best]);
    if (bounds[order[start]] > cutoff) break;  // every later bound is higher still
    const std::size_t end = std::min(count, start + batch);
    tbb::parallel_for(start, end, [&](std::size_t k) {
      const std::size_t i = order[k];
      if (bounds[i] > cutoff) return;
      exact[i] = score.exact(candidates[i]);
      scored[i] = 1;
    });
    for (std::size_t k = start; k < end; ++k) {
      const std::size_t i = order[k];
      if (scored[i] && beats(exact, i, best, count)) best = i;
    }
  }
  return best;
}

}  // namespace vp
