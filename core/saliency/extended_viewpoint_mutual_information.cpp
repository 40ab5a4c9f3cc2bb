// Importance-driven viewpoint mutual information (thesis 5.4, eqs. 5.8, 5.9).
#include <cmath>

#include <tbb/parallel_for.h>

#include "common/error.h"
#include "saliency/mesh_saliency.h"

namespace vp {

std::vector<double> extended_target_distribution(const ViewpointChannel& channel,
                                                 std::span<const double> importance) {
  VP_CHECK(importance.size() == channel.triangle_count());
  std::vector<double> target(channel.triangle_count(), 0.0);
  double total = 0;
  for (std::size_t o = 0; o < target.size(); ++o) {
    target[o] = channel.p_o[o] * importance[o];
    total += target[o];
  }
  if (!(total > 0)) {
    throw Error(ErrorCode::invalid_argument, "polygon importance is zero on every seen polygon");
  }
  for (double& t : target) t /= total;
  return target;
}

std::vector<double> extended_viewpoint_mutual_information(const ViewpointChannel& channel,
                                                          std::span<const double> importance) {
  const std::vector<double> target = extended_target_distribution(channel, importance);
  std::vector<double> evmi(channel.viewpoint_count(), 0.0);
  tbb::parallel_for(std::size_t{0}, channel.viewpoint_count(), [&](std::size_t v) {
    const auto triangles = channel.conditional.row_triangles(v);
    const auto probabilities = channel.conditional.row_areas(v);
    double sum = 0;
    for (std::size_t k = 0; k < triangles.size(); ++k) {
      const double t = target[triangles[k]];
      if (t <= 0) continue;  // zero importance: the polygon is not taken into account (5.9)
      const double x = probabilities[k];
      sum += x * std::log2(x / t);
    }
    evmi[v] = sum;
  });
  return evmi;
}

}  // namespace vp
