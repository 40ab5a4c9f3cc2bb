#pragma once
// The k best matches seen so far, and the test that makes a search in lower-bound order exact:
// once k are held and the worst of them is at most the next candidate's lower bound, no candidate
// left can beat any of them (each has D >= its bound >= that bound).
#include <algorithm>
#include <cstddef>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

namespace vp::server {

template <class T, class Before = std::less<T>>
class BestMatches {
 public:
  explicit BestMatches(std::size_t k, Before before = {}) : k_(k), before_(before) {}

  /// Keeps `item` if it is among the k best by `d` (equal d: ordered by `before`).
  void offer(T item, double d) {
    if (k_ == 0) return;
    if (kept_.size() == k_ && !better(d, item, kept_.back())) return;
    const auto at = std::upper_bound(
        kept_.begin(), kept_.end(), std::pair<double, const T&>(d, item),
        [this](const auto& x, const Entry& y) { return better(x.first, x.second, y); });
    kept_.insert(at, Entry{d, std::move(item)});
    if (kept_.size() > k_) kept_.pop_back();
  }

  /// True once k are held and the worst of them is at most `next_bound`.
  bool proves_exact(double next_bound) const {
    return k_ == 0 || (kept_.size() == k_ && kept_.back().d <= next_bound);
  }

  std::size_t size() const { return kept_.size(); }
  /// The k-th best d once k are held (a candidate at or above it cannot enter), else infinity.
  double worst() const {
    return k_ > 0 && kept_.size() == k_ ? kept_.back().d : std::numeric_limits<double>::infinity();
  }
  /// The kept items, best first.
  std::vector<T> take() && {
    std::vector<T> out;
    out.reserve(kept_.size());
    for (Entry& e : kept_) out.push_back(std::move(e.item));
    return out;
  }

 private:
  struct Entry {
    double d;
    T item;
  };
  bool better(double d, const T& item, const Entry& than) const {
    return d != than.d ? d < than.d : before_(item, than.item);
  }

  std::size_t k_;
  Before before_;
  std::vector<Entry> kept_;  // best first, at most k_
};

}  // namespace vp::server
