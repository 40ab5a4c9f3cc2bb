// Mesh saliency (thesis 5.2, eq. 5.6) over a neighbourhood graph of triangles.
//
// The JS form (5.5) of D(oi,oj), with x = p(oi|v), y = p(oj|v), s = x + y, P = p(oi) + p(oj) and
// w = p(oi)/P, splits into a part that needs only p(O) and a sum over the viewpoints that see both:
//   D(oi,oj) = h(w) + 1/P sum_{v: x,y > 0} p(v) (x log x/s + y log y/s),   h the binary entropy.
// So one pass over the sparse rows p(O|v) gives every pair: scatter the row into a dense buffer,
// then for each visible triangle look its neighbours up in the buffer.
#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "channel/information.h"
#include "common/error.h"
#include "saliency/mesh_saliency.h"

namespace vp {

namespace {

/// Unordered neighbour pairs in compressed rows: row i holds the partners j > i, ascending.
struct PolygonPairs {
  std::vector<std::uint64_t> offsets;  ///< #F+1
  std::vector<std::uint32_t> partners;

  std::size_t pair_count() const { return partners.size(); }
  /// Index of pair {a,b} (a != b, the pair must exist).
  std::size_t index(std::uint32_t a, std::uint32_t b) const {
    if (a > b) std::swap(a, b);
    const auto first = partners.begin() + static_cast<std::ptrdiff_t>(offsets[a]);
    const auto last = partners.begin() + static_cast<std::ptrdiff_t>(offsets[a + 1]);
    return static_cast<std::size_t>(std::lower_bound(first, last, b) - partners.begin());
  }
};

PolygonPairs make_pairs(std::size_t triangle_count,
                        const std::vector<std::vector<std::uint32_t>>& neighbours) {
  std::vector<std::vector<std::uint32_t>> rows(triangle_count);
  for (std::uint32_t o = 0; o < neighbours.size(); ++o) {
    for (const std::uint32_t n : neighbours[o]) {
      VP_CHECK(n < triangle_count);
      if (n == o) continue;
      rows[std::min(o, n)].push_back(std::max(o, n));
    }
  }
  PolygonPairs pairs;
  pairs.offsets.assign(triangle_count + 1, 0);
  for (std::size_t o = 0; o < triangle_count; ++o) {
    auto& row = rows[o];
    std::sort(row.begin(), row.end());
    row.erase(std::unique(row.begin(), row.end()), row.end());
    pairs.offsets[o + 1] = pairs.offsets[o] + row.size();
  }
  pairs.partners.reserve(pairs.offsets.back());
  for (auto& row : rows) {
    pairs.partners.insert(pairs.partners.end(), row.begin(), row.end());
    std::vector<std::uint32_t>().swap(row);
  }
  return pairs;
}

/// Per-thread scratch: the current row as a dense #F buffer and the pair sums.
struct Workspace {
  std::vector<float> row;
  std::vector<double> pair_sums;
  Workspace(std::size_t triangle_count, std::size_t pair_count)
      : row(triangle_count, 0.0f), pair_sums(pair_count, 0.0) {}
};

/// sum_{v: x,y > 0} p(v) (x log x/s + y log y/s) for every pair (the viewpoint part of D).
std::vector<double> shared_viewpoint_sums(const ViewpointChannel& channel,
                                          const PolygonPairs& pairs) {
  const ProjectedAreas& rows = channel.conditional;
  tbb::enumerable_thread_specific<Workspace> workspaces(
      [&] { return Workspace(channel.triangle_count(), pairs.pair_count()); });
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, channel.viewpoint_count()), [&](const auto& range) {
        Workspace& work = workspaces.local();
        for (std::size_t v = range.begin(); v != range.end(); ++v) {
          const double p_v = channel.p_v[v];
          const auto triangles = rows.row_triangles(v);
          const auto probabilities = rows.row_areas(v);
          if (p_v <= 0 || triangles.empty()) continue;
          for (std::size_t k = 0; k < triangles.size(); ++k)
            work.row[triangles[k]] = probabilities[k];
          for (std::size_t k = 0; k < triangles.size(); ++k) {
            const std::uint32_t o = triangles[k];
            const double x = probabilities[k];
            for (std::uint64_t e = pairs.offsets[o]; e < pairs.offsets[o + 1]; ++e) {
              const double y = work.row[pairs.partners[e]];
              if (y <= 0) continue;
              const double s = x + y;
              work.pair_sums[e] += p_v * (x * std::log2(x / s) + y * std::log2(y / s));
            }
          }
          for (const std::uint32_t o : triangles) work.row[o] = 0.0f;
        }
      });
  std::vector<double> sums(pairs.pair_count(), 0.0);
  workspaces.combine_each([&](const Workspace& work) {
    for (std::size_t e = 0; e < sums.size(); ++e) sums[e] += work.pair_sums[e];
  });
  return sums;
}

}  // namespace

std::vector<double> mesh_saliency(const ViewpointChannel& channel,
                                  const std::vector<std::vector<std::uint32_t>>& neighbours) {
  const std::size_t triangle_count = channel.triangle_count();
  VP_CHECK(neighbours.size() == triangle_count);
  const PolygonPairs pairs = make_pairs(triangle_count, neighbours);
  std::vector<double> dissimilarity = shared_viewpoint_sums(channel, pairs);

  // Add the p(O) part and normalize: D = h(w) + sum / P (5.5), 0 when either polygon is unseen.
  tbb::parallel_for(std::size_t{0}, triangle_count, [&](std::size_t i) {
    for (std::uint64_t e = pairs.offsets[i]; e < pairs.offsets[i + 1]; ++e) {
      const double p_i = channel.p_o[i];
      const double p_j = channel.p_o[pairs.partners[e]];
      const double merged = p_i + p_j;
      if (p_i <= 0 || p_j <= 0) {
        dissimilarity[e] = 0;
        continue;
      }
      const double d =
          entropy_term(p_i / merged) + entropy_term(p_j / merged) + dissimilarity[e] / merged;
      dissimilarity[e] = std::max(d, 0.0);  // JS >= 0; clamp rounding only
    }
  });

  std::vector<double> saliency(triangle_count, 0.0);
  tbb::parallel_for(std::size_t{0}, triangle_count, [&](std::size_t o) {
    double sum = 0;
    std::size_t count = 0;
    for (const std::uint32_t n : neighbours[o]) {
      if (n == o) continue;
      sum += dissimilarity[pairs.index(static_cast<std::uint32_t>(o), n)];
      ++count;
    }
    saliency[o] = count > 0 ? sum / static_cast<double>(count) : 0.0;
  });
  return saliency;
}

}  // namespace vp
