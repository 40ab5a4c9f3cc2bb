#include "mesh/triangle_patches.h"

#include <algorithm>
#include <limits>
#include <string>

#include "common/error.h"

namespace vp {

std::vector<std::uint32_t> equal_area_patches(
    std::span<const double> areas, const std::vector<std::vector<std::uint32_t>>& adjacency,
    std::size_t target_count) {
  if (adjacency.size() != areas.size()) {
    throw Error(ErrorCode::invalid_argument, "patches: " + std::to_string(areas.size()) +
                                                 " areas for " + std::to_string(adjacency.size()) +
                                                 " adjacency lists");
  }
  if (target_count == 0) throw Error(ErrorCode::invalid_argument, "patches: target count is 0");
  double total = 0;
  for (const double a : areas) total += a;
  const double target = total / static_cast<double>(target_count);

  constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> patch(areas.size(), none);
  std::vector<std::uint32_t> queue;
  queue.reserve(areas.size());
  std::uint32_t next = 0;
  for (std::size_t seed = 0; seed < areas.size(); ++seed) {
    if (patch[seed] != none) continue;
    const std::uint32_t id = next++;
    double area = 0;
    queue.clear();
    queue.push_back(static_cast<std::uint32_t>(seed));
    patch[seed] = id;
    // Breadth-first: a triangle is marked when it is queued; the patch is the seed and every
    // triangle dequeued before the area reached the target, the ones still queued are given back.
    std::size_t head = 0;
    for (; head < queue.size() && (head == 0 || area < target); ++head) {  // the seed always
      const std::uint32_t t = queue[head];
      area += areas[t];
      for (const std::uint32_t u : adjacency[t]) {
        VP_CHECK(u < areas.size());
        if (patch[u] == none) {
          patch[u] = id;
          queue.push_back(u);
        }
      }
    }
    for (std::size_t k = head; k < queue.size(); ++k) patch[queue[k]] = none;
  }
  return patch;
}

std::size_t patch_count(std::span<const std::uint32_t> patch_of_triangle) {
  if (patch_of_triangle.empty()) return 0;
  return std::size_t{*std::max_element(patch_of_triangle.begin(), patch_of_triangle.end())} + 1;
}

}  // namespace vp
