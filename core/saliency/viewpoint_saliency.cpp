// Viewpoint saliency (thesis 5.3, eq. 5.7): polygon saliency carried to the viewpoints through
// p(v|o).
#include <tbb/parallel_for.h>

#include "common/error.h"
#include "saliency/mesh_saliency.h"

namespace vp {

std::vector<double> viewpoint_saliency(const ViewpointChannel& channel,
                                       std::span<const double> polygon_saliency) {
  VP_CHECK(polygon_saliency.size() == channel.triangle_count());
  std::vector<double> saliency(channel.viewpoint_count(), 0.0);
  tbb::parallel_for(std::size_t{0}, channel.viewpoint_count(), [&](std::size_t v) {
    const auto triangles = channel.conditional.row_triangles(v);
    const auto probabilities = channel.conditional.row_areas(v);
    double sum = 0;
    for (std::size_t k = 0; k < triangles.size(); ++k) {
      const std::uint32_t o = triangles[k];
      // p(v|o) = p(v) p(o|v) / p(o); p(o) > 0 since o is seen from v (unless p(v) = 0).
      if (channel.p_o[o] > 0) sum += polygon_saliency[o] * probabilities[k] / channel.p_o[o];
    }
    saliency[v] = channel.p_v[v] * sum;
  });
  return saliency;
}

}  // namespace vp
