// Guided and exploratory tours over the viewpoint sphere (thesis 4.2).
#include "selection/tours.h"

#include <algorithm>
#include <deque>
#include <limits>

#include "channel/viewpoint_measures.h"
#include "common/error.h"
#include "selection/least_score.h"
#include "selection/mutual_information_merge.h"

namespace vp {

namespace {

/// VMI-ratio of the merge of path[0..k] for every k.
std::vector<double> merged_ratios(const ViewpointChannel& channel,
                                  std::span<const std::uint32_t> path) {
  const double total =
      channel_mutual_information(channel, all_viewpoint_mutual_information(channel));
  MergedViewpoint merged = empty_merge(channel.triangle_count());
  std::vector<double> ratios;
  ratios.reserve(path.size());
  for (const std::uint32_t v : path) {
    merge_into(merged, channel, v);
    ratios.push_back(total > 0 ? merged_mutual_information(merged, channel) / total : 0.0);
  }
  return ratios;
}

/// JS divergences (3.9) between viewpoints, each viewpoint's H(O|v) (2.8) computed once.
class JsDissimilarity {
 public:
  explicit JsDissimilarity(const ViewpointChannel& channel)
      : channel_(channel), entropy_(channel.viewpoint_count(), -1.0) {}
  double operator()(std::uint32_t a, std::uint32_t b) {
    return viewpoint_dissimilarity_js(channel_, a, b, entropy(a), entropy(b));
  }

 private:
  double entropy(std::uint32_t v) {
    if (entropy_[v] < 0) entropy_[v] = viewpoint_entropy(channel_, v);
    return entropy_[v];
  }

  const ViewpointChannel& channel_;
  std::vector<double> entropy_;  ///< #N H(O|v), -1 until computed
};

/// The first of `candidates` least dissimilar (3.9) to `from`.
std::vector<std::uint32_t>::iterator nearest(std::vector<std::uint32_t>& candidates,
                                             std::uint32_t from, JsDissimilarity& js) {
  auto nearest = candidates.begin();
  double least = std::numeric_limits<double>::infinity();
  for (auto it = candidates.begin(); it != candidates.end(); ++it) {
    const double d = js(from, *it);
    if (d < least) {
      least = d;
      nearest = it;
    }
  }
  return nearest;
}

/// Hop distance of every viewpoint to `target` through unvisited viewpoints (-1: unreachable).
std::vector<int> hops_to(const ViewpointSphere& sphere, std::uint32_t target,
                         const std::vector<char>& visited) {
  std::vector<int> hops(sphere.size(), -1);
  std::deque<std::uint32_t> queue{target};
  hops[target] = 0;
  while (!queue.empty()) {
    const std::uint32_t v = queue.front();
    queue.pop_front();
    for (const std::uint32_t n : sphere.neighbours[v]) {
      if (hops[n] >= 0 || visited[n]) continue;
      hops[n] = hops[v] + 1;
      queue.push_back(n);
    }
  }
  return hops;
}

}  // namespace

Tour guided_tour(const ViewpointChannel& channel, const ViewpointSphere& sphere,
                 std::span<const std::uint32_t> best_views) {
  VP_CHECK(!best_views.empty() && sphere.size() == channel.viewpoint_count());
  Tour tour;
  std::vector<char> visited(sphere.size(), 0);
  tour.path.push_back(best_views[0]);
  visited[best_views[0]] = 1;
  std::vector<std::uint32_t> remaining(best_views.begin() + 1, best_views.end());
  std::uint32_t last_reached = best_views[0];
  JsDissimilarity js(channel);

  for (;;) {
    std::erase_if(remaining, [&](std::uint32_t v) { return visited[v] != 0; });
    if (remaining.empty()) break;
    // Next target: the remaining best view nearest to the last one reached (3.9).
    const auto target_it = nearest(remaining, last_reached, js);
    const std::uint32_t target = *target_it;
    remaining.erase(target_it);

    // Walk: each step to an unvisited neighbour one hop nearer the target, the least dissimilar.
    const std::vector<int> hops = hops_to(sphere, target, visited);
    std::uint32_t current = tour.path.back();
    while (current != target) {
      std::uint32_t next = current;
      double next_dissimilarity = std::numeric_limits<double>::infinity();
      int next_hops = std::numeric_limits<int>::max();
      for (const std::uint32_t n : sphere.neighbours[current]) {
        if (visited[n] || hops[n] < 0 || hops[n] > next_hops) continue;
        const double d = js(n, target);
        if (hops[n] < next_hops || d < next_dissimilarity) {
          next = n;
          next_hops = hops[n];
          next_dissimilarity = d;
        }
      }
      if (next == current) break;  // the target cannot be reached without repeating a viewpoint
      tour.path.push_back(next);
      visited[next] = 1;
      current = next;
    }
    if (current == target) last_reached = target;
  }
  tour.ratio = merged_ratios(channel, tour.path);
  return tour;
}

Tour exploratory_tour(const ViewpointChannel& channel, const ViewpointSphere& sphere,
                      const ExploratoryTourSettings& settings) {
  VP_CHECK(sphere.size() == channel.viewpoint_count() && sphere.size() > 0);
  const std::vector<double> vmi = all_viewpoint_mutual_information(channel);
  std::uint32_t start = 0;
  for (std::uint32_t v = 1; v < vmi.size(); ++v) {
    const bool seen = channel.p_v[v] > 0;
    if (seen && (channel.p_v[start] <= 0 || vmi[v] < vmi[start])) start = v;
  }

  const double total = channel_mutual_information(channel, vmi);
  Tour tour;
  std::vector<char> visited(sphere.size(), 0);
  MutualInformationMerge merge(channel, vmi);
  const CandidateScore scores = scores_of(merge);
  std::uint32_t current = start;
  for (;;) {
    tour.path.push_back(current);
    visited[current] = 1;
    merge.add(current);
    const double ratio = total > 0 ? merge.value() / total : 0.0;
    tour.ratio.push_back(ratio);
    if (ratio < settings.ratio_threshold) break;
    if (settings.max_steps > 0 && tour.path.size() >= settings.max_steps) break;
    // The most novel neighbour: the one whose merge with everything seen has the least I(v^,O)
    // (the first in the sphere's order on ties).
    std::vector<std::uint32_t> unvisited;
    for (const std::uint32_t n : sphere.neighbours[current]) {
      if (!visited[n]) unvisited.push_back(n);
    }
    if (unvisited.empty()) break;  // every neighbour already visited
    current = unvisited[least_score(unvisited, scores)];
  }
  return tour;
}

}  // namespace vp
