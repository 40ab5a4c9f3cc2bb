#include "bound_graph.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>

namespace vp::bench {

namespace {
constexpr std::uint32_t kEntries = 8;
}

BoundGraph::BoundGraph(const server::LowBandBound& bound,
                       const std::vector<HarmonicSignature>& models, std::size_t links)
    : bound_(bound),
      models_(models),
      links_(links),
      neighbours_(models.size()),
      seen_(models.size(), 0) {}

std::vector<BoundGraph::Found> BoundGraph::walk(const server::LowBandBound::Query& query,
                                                std::size_t among, std::size_t breadth,
                                                std::uint32_t seed) {
  ++walk_;
  std::priority_queue<Found, std::vector<Found>, std::greater<Found>> open;  // nearest on top
  std::priority_queue<Found> best;  // the breadth nearest so far, farthest on top
  std::vector<std::uint32_t> fresh;
  std::vector<double> bounds;
  // Bounds the models in `fresh` (on every core) and keeps those that may be among the best (a
  // bound stops once it cannot be: LowBandBound's `enough`).
  auto bound_fresh = [&] {
    bounds.resize(fresh.size());
    const double enough =
        best.size() == breadth ? best.top().bound : std::numeric_limits<double>::infinity();
    tbb::parallel_for(std::size_t{0}, fresh.size(),
                      [&](std::size_t i) { bounds[i] = bound_(query, models_[fresh[i]], enough); });
    bounds_ += fresh.size();
    for (std::size_t i = 0; i < fresh.size(); ++i) {
      if (best.size() == breadth && bounds[i] >= best.top().bound) continue;
      open.push({bounds[i], fresh[i]});
      best.push({bounds[i], fresh[i]});
      if (best.size() > breadth) best.pop();
    }
    fresh.clear();
  };
  auto visit = [&](std::uint32_t model) {
    if (seen_[model] == walk_) return;
    seen_[model] = walk_;
    fresh.push_back(model);
  };
  for (std::uint32_t k = 0; k < kEntries && k < among; ++k) {
    visit(static_cast<std::uint32_t>((seed * 2654435761u + k * 40503u) % among));
  }
  bound_fresh();
  while (!open.empty()) {
    const Found nearest = open.top();
    open.pop();
    if (best.size() == breadth && nearest.bound > best.top().bound) break;
    for (const Found& n : neighbours_[nearest.model]) visit(n.model);
    bound_fresh();
  }
  std::vector<Found> out(best.size());
  for (std::size_t i = out.size(); i-- > 0; best.pop()) out[i] = best.top();
  return out;
}

void BoundGraph::build(std::size_t breadth) {
  for (std::size_t i = 1; i < models_.size(); ++i) {
    std::vector<Found> nearest =
        walk(bound_.prepare(models_[i]), i, breadth, static_cast<std::uint32_t>(i));
    if (nearest.size() > links_) nearest.resize(links_);
    for (const Found& n : nearest) {
      neighbours_[i].push_back(n);
      std::vector<Found>& back = neighbours_[n.model];
      back.push_back({n.bound, static_cast<std::uint32_t>(i)});
      if (back.size() > 2 * links_) {
        std::nth_element(back.begin(), back.begin() + static_cast<std::ptrdiff_t>(2 * links_),
                         back.end());
        back.resize(2 * links_);
      }
    }
  }
}

std::vector<BoundGraph::Found> BoundGraph::search(const HarmonicSignature& query,
                                                  std::size_t breadth, std::uint32_t seed) {
  return walk(bound_.prepare(query), models_.size(), breadth, seed);
}

}  // namespace vp::bench
