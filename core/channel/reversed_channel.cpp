#include "channel/reversed_channel.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "channel/information.h"
#include "common/error.h"

namespace vp {

namespace {

/// Adds p(v) p(o|v) log2(p(o|v)/p(o)) of viewpoint v to `sums` (#F), for I(o,V) of (5.2).
void add_weighted_terms(const ViewpointChannel& channel, std::size_t v, std::vector<double>& sums) {
  const double pv = channel.p_v[v];
  if (pv == 0) return;
  const auto tris = channel.conditional.row_triangles(v);
  const auto probs = channel.conditional.row_areas(v);
  for (std::size_t k = 0; k < tris.size(); ++k) {
    const double p = probs[k];
    if (p > 0) sums[tris[k]] += pv * p * std::log2(p / channel.p_o[tris[k]]);
  }
}

}  // namespace

std::vector<double> polygonal_mutual_information(const ViewpointChannel& channel) {
  const std::size_t f = channel.triangle_count();
  // By Bayes p(v|o)/p(v) = p(o|v)/p(o), so I(o,V) = (1/p(o)) sum_v p(v) p(o|v) log2(p(o|v)/p(o)):
  // one pass over the forward rows, with no transposed matrix.
  // One dense accumulator per thread (a reduction by value would copy #F doubles per chunk).
  tbb::enumerable_thread_specific<std::vector<double>> sums(std::vector<double>(f, 0.0));
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, channel.viewpoint_count(), 16),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t v = r.begin(); v < r.end(); ++v) {
                        add_weighted_terms(channel, v, sums.local());
                      }
                    });
  std::vector<double> pmi(f, 0.0);
  for (const std::vector<double>& acc : sums) {
    for (std::size_t o = 0; o < f; ++o) pmi[o] += acc[o];
  }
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
