#include "channel/channel.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/error.h"

namespace vp {

namespace {

// Normalizes each row of projected areas to p(o|v) in place; returns the row totals a_t(v).
std::vector<double> normalize_rows(ProjectedAreas& rows) {
  const std::size_t n = rows.viewpoint_count();
  std::vector<double> totals(n, 0.0);
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t v) {
    const std::span<float> areas = rows.mutable_row_areas(v);
    double total = 0;
    for (const float a : areas) total += a;
    totals[v] = total;
    if (total > 0) {
      for (float& a : areas) a = static_cast<float>(a / total);
    }
  });
  return totals;
}

std::vector<double> normalized_importance(std::span<const double> importance,
                                          const std::vector<double>& view_area) {
  if (importance.size() != view_area.size()) {
    throw Error(ErrorCode::invalid_argument,
                "viewpoint importance needs one value per viewpoint (" +
                    std::to_string(view_area.size()) + ")");
  }
  std::vector<double> p(importance.size(), 0.0);
  double total = 0;
  for (std::size_t v = 0; v < p.size(); ++v) {
    if (!(importance[v] >= 0) || !std::isfinite(importance[v])) {
      throw Error(ErrorCode::invalid_argument, "viewpoint importance must be finite and >= 0");
    }
    // A viewpoint that sees nothing has no distribution p(O|v): it cannot carry probability.
    if (view_area[v] > 0) p[v] = importance[v];
    total += p[v];
  }
  if (!(total > 0)) {
    throw Error(ErrorCode::invalid_argument,
                "viewpoint importance is zero on every viewpoint that sees the object");
  }
  for (auto& x : p) x /= total;
  return p;
}

ViewpointChannel build(ProjectedAreas areas, std::span<const double> importance, bool from_area) {
  if (areas.viewpoint_count() == 0) throw Error(ErrorCode::bad_input, "no viewpoints");
  ViewpointChannel channel;
  channel.view_area = normalize_rows(areas);
  channel.visible_count.resize(areas.viewpoint_count());
  for (std::size_t v = 0; v < areas.viewpoint_count(); ++v) {
    channel.visible_count[v] = static_cast<std::uint32_t>(areas.row_size(v));
  }
  const double seen = std::accumulate(channel.view_area.begin(), channel.view_area.end(), 0.0);
  if (!(seen > 0)) throw Error(ErrorCode::bad_input, "no viewpoint sees the mesh");
  channel.p_v = normalized_importance(
      from_area ? std::span<const double>(channel.view_area) : importance, channel.view_area);
  channel.conditional = std::move(areas);
  channel.p_o = output_distribution(channel.conditional, channel.p_v);
  return channel;
}

}  // namespace

std::vector<double> output_distribution(const ProjectedAreas& conditional,
                                        std::span<const double> p_v) {
  VP_CHECK(p_v.size() == conditional.viewpoint_count());
  std::vector<double> p_o(conditional.triangle_count, 0.0);
  // In parallel over ranges of triangles, each summing over viewpoints in order: the same sums,
  // in the same order, as one serial pass (results do not depend on the thread count).
  constexpr std::size_t kTrianglesPerTask = 16384;
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, conditional.triangle_count, kTrianglesPerTask),
      [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t v = 0; v < p_v.size(); ++v) {
          if (p_v[v] == 0) continue;
          const auto tris = conditional.row_triangles(v);
          const auto probs = conditional.row_areas(v);
          const auto first = std::lower_bound(tris.begin(), tris.end(), range.begin());
          for (auto k = static_cast<std::size_t>(first - tris.begin());
               k < tris.size() && tris[k] < range.end(); ++k) {
            p_o[tris[k]] += p_v[v] * probs[k];  // eq. (3.1)
          }
        }
      });
  return p_o;
}

ViewpointChannel make_channel(ProjectedAreas areas, InputDistribution input) {
  if (input == InputDistribution::area) return build(std::move(areas), {}, true);
  const std::vector<double> ones(areas.viewpoint_count(), 1.0);
  return build(std::move(areas), ones, false);
}

ViewpointChannel make_channel(ProjectedAreas areas, std::span<const double> importance) {
  return build(std::move(areas), importance, false);
}

ViewpointChannel with_input_distribution(ViewpointChannel channel,
                                         std::span<const double> importance) {
  channel.p_v = normalized_importance(importance, channel.view_area);
  channel.p_o = output_distribution(channel.conditional, channel.p_v);
  return channel;
}

}  // namespace vp
