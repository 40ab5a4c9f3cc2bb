#include "channel/reversed_channel.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>

#include "channel/information.h"
#include "common/error.h"

namespace vp {

std::vector<double> polygonal_mutual_information(const ViewpointChannel& channel) {
  const std::size_t f = channel.triangle_count();
  // By Bayes p(v|o)/p(v) = p(o|v)/p(o), so I(o,V) = (1/p(o)) sum_v p(v) p(o|v) log2(p(o|v)/p(o)):
  // one pass over the forward rows, with no transposed matrix.
  std::vector<double> pmi = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, channel.viewpoint_count(), 16),
      std::vector<double>(f, 0.0),
      [&](const tbb::blocked_range<std::size_t>& r, std::vector<double> acc) {
        for (std::size_t v = r.begin(); v < r.end(); ++v) {
          const double pv = channel.p_v[v];
          if (pv == 0) continue;
          const auto tris = channel.conditional.row_triangles(v);
          const auto probs = channel.conditional.row_areas(v);
          for (std::size_t k = 0; k < tris.size(); ++k) {
            const double p = probs[k];
            if (p > 0) acc[tris[k]] += pv * p * std::log2(p / channel.p_o[tris[k]]);
          }
        }
        return acc;
      },
      [](std::vector<double> a, const std::vector<double>& b) {
        for (std::size_t i = 0; i < a.size(); ++i) a[i] += b[i];
        return a;
      });
  for (std::size_t o = 0; o < f; ++o)
    pmi[o] = channel.p_o[o] > 0 ? pmi[o] / channel.p_o[o] : 0.0;  // (5.2)
  return pmi;
}

double reversed_mutual_information(const ViewpointChannel& channel) {
  const auto pmi = polygonal_mutual_information(channel);
  double total = 0;
  for (std::size_t o = 0; o < pmi.size(); ++o) total += channel.p_o[o] * pmi[o];  // eq. (5.1)
  return total;
}

std::vector<double> viewpoint_given_polygon(const ViewpointChannel& channel, std::size_t o) {
  if (o >= channel.triangle_count()) {
    throw Error(ErrorCode::invalid_argument, "triangle " + std::to_string(o) + " out of range");
  }
  std::vector<double> p(channel.viewpoint_count(), 0.0);
  if (!(channel.p_o[o] > 0)) return p;
  for (std::size_t v = 0; v < p.size(); ++v) {
    const auto tris = channel.conditional.row_triangles(v);
    const auto it = std::lower_bound(tris.begin(), tris.end(), static_cast<std::uint32_t>(o));
    if (it == tris.end() || *it != o) continue;
    const double p_o_given_v =
        channel.conditional.row_areas(v)[static_cast<std::size_t>(it - tris.begin())];
    p[v] = channel.p_v[v] * p_o_given_v / channel.p_o[o];  // Bayes
  }
  return p;
}

double input_entropy(const ViewpointChannel& channel) {
  return entropy(channel.p_v);
}

}  // namespace vp
