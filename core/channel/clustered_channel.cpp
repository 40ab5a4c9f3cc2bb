#include "channel/clustered_channel.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <string>
#include <vector>

#include "common/error.h"
#include "mesh/triangle_patches.h"

namespace vp {

ViewpointChannel cluster_polygons(const ViewpointChannel& channel,
                                  std::span<const std::uint32_t> cluster_of) {
  if (cluster_of.size() != channel.triangle_count()) {
    throw Error(ErrorCode::invalid_argument,
                "clustering: " + std::to_string(cluster_of.size()) + " cluster ids for " +
                    std::to_string(channel.triangle_count()) + " polygons");
  }
  const std::size_t clusters = patch_count(cluster_of);
  const std::size_t n = channel.viewpoint_count();
  // Each row summed into a dense scratch over the clusters, one per thread, of which only the
  // entries a row touched are read and cleared (a mesh of many small components can have almost
  // as many clusters as polygons).
  std::vector<std::vector<std::uint32_t>> ids(n);
  std::vector<std::vector<float>> values(n);
  tbb::enumerable_thread_specific<std::vector<double>> scratch(
      [clusters] { return std::vector<double>(clusters, 0.0); });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const auto& range) {
    std::vector<double>& sum = scratch.local();
    for (std::size_t v = range.begin(); v < range.end(); ++v) {
      const auto triangles = channel.conditional.row_triangles(v);
      const auto p = channel.conditional.row_areas(v);
      std::vector<std::uint32_t>& touched = ids[v];
      for (std::size_t k = 0; k < triangles.size(); ++k) {
        const std::uint32_t c = cluster_of[triangles[k]];
        if (sum[c] == 0) touched.push_back(c);
        sum[c] += p[k] > 0 ? p[k] : 0;
      }
      std::sort(touched.begin(), touched.end());
      touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
      for (const std::uint32_t c : touched) {
        values[v].push_back(static_cast<float>(sum[c]));
        sum[c] = 0;
      }
    }
  });

  ViewpointChannel out;
  out.p_v = channel.p_v;
  out.view_area = channel.view_area;
  out.conditional.triangle_count = clusters;
  out.conditional.view_solid_angle = channel.conditional.view_solid_angle;
  out.visible_count.resize(n);
  for (std::size_t v = 0; v < n; ++v) {
    out.conditional.append_row(ids[v], values[v]);
    out.visible_count[v] = static_cast<std::uint32_t>(ids[v].size());
  }
  out.p_o = output_distribution(out.conditional, out.p_v);  // eq. (3.1)
  return out;
}

}  // namespace vp
