#include "channel/viewpoint_measures.h"

#include <tbb/parallel_for.h>

#include <cmath>

#include "channel/information.h"
#include "common/error.h"

namespace vp {

namespace {

void check_viewpoint(const ViewpointChannel& channel, std::size_t v) {
  if (v >= channel.viewpoint_count()) {
    throw Error(ErrorCode::invalid_argument, "viewpoint " + std::to_string(v) + " out of range");
  }
}

// Walks the union of two sorted sparse rows, calling f(pi, pj, o) with 0 where a row lacks o.
template <typename F>
void for_each_union(const ViewpointChannel& channel, std::size_t vi, std::size_t vj, F&& f) {
  const auto ti = channel.conditional.row_triangles(vi), tj = channel.conditional.row_triangles(vj);
  const auto pi = channel.conditional.row_areas(vi), pj = channel.conditional.row_areas(vj);
  std::size_t a = 0, b = 0;
  while (a < ti.size() || b < tj.size()) {
    if (b == tj.size() || (a < ti.size() && ti[a] < tj[b])) {
      f(static_cast<double>(pi[a]), 0.0, ti[a]);
      ++a;
    } else if (a == ti.size() || tj[b] < ti[a]) {
      f(0.0, static_cast<double>(pj[b]), tj[b]);
      ++b;
    } else {
      f(static_cast<double>(pi[a]), static_cast<double>(pj[b]), ti[a]);
      ++a;
      ++b;
    }
  }
}

/// The angle (rad) between two viewpoints of the sphere.
double neighbour_angle(const ViewpointSphere& sphere, std::size_t a, std::size_t b) {
  const Vec3& p = sphere.positions[a];
  const Vec3& q = sphere.positions[b];
  return std::atan2(norm(cross(p, q)), dot(p, q));
}

/// KL term p log2(p/q) with 0 log 0 = 0.
double kl_term(double p, double q) {
  return p > 0 ? p * std::log2(p / q) : 0.0;
}

}  // namespace

double viewpoint_entropy(const ViewpointChannel& channel, std::size_t v) {
  check_viewpoint(channel, v);
  double h = 0;
  for (const float p : channel.conditional.row_areas(v)) h += entropy_term(p);  // eq. (2.8)
  return h;
}

double viewpoint_mutual_information(const ViewpointChannel& channel, std::size_t v) {
  check_viewpoint(channel, v);
  const auto tris = channel.conditional.row_triangles(v);
  const auto probs = channel.conditional.row_areas(v);
  double i = 0;
  for (std::size_t k = 0; k < tris.size(); ++k)
    i += kl_term(probs[k], channel.p_o[tris[k]]);  // (3.4)
  return i;
}

double viewpoint_kullback_leibler(const ViewpointChannel& channel, std::size_t v,
                                  std::span<const double> triangle_areas) {
  check_viewpoint(channel, v);
  VP_CHECK(triangle_areas.size() == channel.triangle_count());
  double total_area = 0;
  for (const double a : triangle_areas) total_area += a;
  const auto tris = channel.conditional.row_triangles(v);
  const auto probs = channel.conditional.row_areas(v);
  double kl = 0;
  for (std::size_t k = 0; k < tris.size(); ++k) {
    kl += kl_term(probs[k], triangle_areas[tris[k]] / total_area);  // eq. (2.9)
  }
  return kl;
}

double heuristic_measure(const ViewpointChannel& channel, std::size_t v, double view_solid_angle) {
  check_viewpoint(channel, v);
  VP_CHECK(view_solid_angle > 0);
  // eq. (2.7): ceil(P/(P+1)) is 1 for every visible polygon; pixel counts become solid angles.
  return static_cast<double>(channel.visible_count[v]) /
             static_cast<double>(channel.triangle_count()) +
         channel.view_area[v] / view_solid_angle;
}

std::vector<double> all_viewpoint_mutual_information(const ViewpointChannel& channel) {
  std::vector<double> vmi(channel.viewpoint_count());
  tbb::parallel_for(std::size_t{0}, vmi.size(),
                    [&](std::size_t v) { vmi[v] = viewpoint_mutual_information(channel, v); });
  return vmi;
}

ChannelTotals channel_totals(const ViewpointChannel& channel) {
  ChannelTotals totals;
  totals.H_O = entropy(channel.p_o);
  // Each viewpoint's terms in parallel, summed in viewpoint order (the same sums on any cores).
  const std::size_t n = channel.viewpoint_count();
  std::vector<double> h(n, 0.0), vmi(n, 0.0);
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t v) {
    if (channel.p_v[v] == 0) return;
    h[v] = channel.p_v[v] * viewpoint_entropy(channel, v);  // eq. (3.2)
    vmi[v] = viewpoint_mutual_information(channel, v);
  });
  for (std::size_t v = 0; v < n; ++v) totals.H_O_given_V += h[v];
  totals.I_VO = channel_mutual_information(channel, vmi);
  return totals;
}

double channel_mutual_information(const ViewpointChannel& channel, std::span<const double> vmi) {
  VP_CHECK(vmi.size() == channel.viewpoint_count());
  double total = 0;
  for (std::size_t v = 0; v < vmi.size(); ++v) {
    if (channel.p_v[v] != 0) total += channel.p_v[v] * vmi[v];  // eq. (3.3)
  }
  return total;
}

double viewpoint_dissimilarity(const ViewpointChannel& channel, std::size_t vi, std::size_t vj) {
  check_viewpoint(channel, vi);
  check_viewpoint(channel, vj);
  const double merged_p = channel.p_v[vi] + channel.p_v[vj];  // eq. (3.5)
  if (!(merged_p > 0)) return 0.0;
  const double wi = channel.p_v[vi] / merged_p, wj = channel.p_v[vj] / merged_p;
  double merged_vmi = 0;
  for_each_union(channel, vi, vj, [&](double pi, double pj, std::uint32_t o) {
    merged_vmi += kl_term(wi * pi + wj * pj, channel.p_o[o]);  // I(v^,O) with p(o|v^) of eq. (3.6)
  });
  // eq. (3.8)
  return wi * viewpoint_mutual_information(channel, vi) +
         wj * viewpoint_mutual_information(channel, vj) - merged_vmi;
}

double viewpoint_dissimilarity_js(const ViewpointChannel& channel, std::size_t vi, std::size_t vj) {
  check_viewpoint(channel, vi);
  check_viewpoint(channel, vj);
  if (!(channel.p_v[vi] + channel.p_v[vj] > 0)) return 0.0;
  return viewpoint_dissimilarity_js(channel, vi, vj, viewpoint_entropy(channel, vi),
                                    viewpoint_entropy(channel, vj));
}

double viewpoint_dissimilarity_js(const ViewpointChannel& channel, std::size_t vi, std::size_t vj,
                                  double entropy_i, double entropy_j) {
  check_viewpoint(channel, vi);
  check_viewpoint(channel, vj);
  const double merged_p = channel.p_v[vi] + channel.p_v[vj];
  if (!(merged_p > 0)) return 0.0;
  const double wi = channel.p_v[vi] / merged_p, wj = channel.p_v[vj] / merged_p;
  double mixture = 0;
  for_each_union(channel, vi, vj, [&](double pi, double pj, std::uint32_t) {
    mixture += entropy_term(wi * pi + wj * pj);
  });
  return mixture - wi * entropy_i - wj * entropy_j;  // eq. (3.9) with JS of eq. (2.6)
}

double viewpoint_unstability(const ViewpointChannel& channel, const ViewpointSphere& sphere,
                             std::size_t v) {
  check_viewpoint(channel, v);
  VP_CHECK(sphere.size() == channel.viewpoint_count());
  const auto& neighbours = sphere.neighbours[v];
  if (neighbours.empty()) return 0.0;
  double sum = 0;
  for (const auto j : neighbours) sum += viewpoint_dissimilarity(channel, v, j);
  return sum / static_cast<double>(neighbours.size());  // eq. (3.10)
}

double mean_squared_neighbour_angle(const ViewpointSphere& sphere) {
  double sum = 0;
  std::size_t pairs = 0;
  for (std::size_t v = 0; v < sphere.size(); ++v) {
    for (const auto j : sphere.neighbours[v]) {
      const double theta = neighbour_angle(sphere, v, j);
      sum += theta * theta;
      ++pairs;
    }
  }
  return pairs > 0 ? sum / static_cast<double>(pairs) : 0.0;
}

double spacing_normalized_unstability(const ViewpointChannel& channel,
                                      const ViewpointSphere& sphere, std::size_t v,
                                      double mean_squared_angle) {
  check_viewpoint(channel, v);
  VP_CHECK(sphere.size() == channel.viewpoint_count());
  const auto& neighbours = sphere.neighbours[v];
  if (neighbours.empty()) return 0.0;
  double sum = 0;
  for (const auto j : neighbours) {
    const double theta = neighbour_angle(sphere, v, j);
    VP_CHECK(theta > 0);
    sum += viewpoint_dissimilarity(channel, v, j) * (mean_squared_angle / (theta * theta));
  }
  return sum / static_cast<double>(neighbours.size());  // eq. (3.10), per squared angle
}

std::vector<double> unstability_sphere(const ViewpointChannel& channel,
                                       const ViewpointSphere& sphere) {
  VP_CHECK(sphere.size() == channel.viewpoint_count());
  const double mean_squared_angle = mean_squared_neighbour_angle(sphere);
  std::vector<double> u(channel.viewpoint_count());
  tbb::parallel_for(std::size_t{0}, u.size(), [&](std::size_t v) {
    u[v] = spacing_normalized_unstability(channel, sphere, v, mean_squared_angle);
  });
  return u;
}

ViewpointMeasureSpheres measure_every_viewpoint(const ViewpointChannel& channel,
                                                std::span<const double> triangle_areas,
                                                double view_solid_angle) {
  const std::size_t n = channel.viewpoint_count();
  ViewpointMeasureSpheres out;
  for (auto* s : {&out.vmi, &out.entropy, &out.kullback, &out.heuristic}) {
    s->resize(n);
  }
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t v) {
    out.vmi[v] = viewpoint_mutual_information(channel, v);
    out.entropy[v] = viewpoint_entropy(channel, v);
    out.kullback[v] = viewpoint_kullback_leibler(channel, v, triangle_areas);
    out.heuristic[v] = heuristic_measure(channel, v, view_solid_angle);
  });
  return out;
}

}  // namespace vp
