#include "similarity/compute_descriptor.h"

#include <numeric>

#include "channel/patch_unstability.h"
#include "channel/viewpoint_measures.h"
#include "common/error.h"
#include "mesh/adjacency.h"
#include "saliency/mesh_saliency.h"

namespace vp {

namespace {

std::vector<float> to_floats(std::span<const double> values) {
  return std::vector<float>(values.begin(), values.end());
}

}  // namespace

Descriptor descriptor_from_channel(const Mesh& normalized_mesh, const ChannelAnalysis& analysis,
                                   const ChannelSettings& settings,
                                   std::vector<double>* polygon_saliency) {
  const ViewpointChannel& channel = analysis.channel;
  VP_CHECK(channel.viewpoint_count() == settings.viewpoints);
  const auto adjacency = edge_adjacent_triangles(normalized_mesh);
  std::vector<double> saliency = mesh_saliency(channel, adjacency);  // (5.6)
  const std::vector<double> areas = triangle_areas(normalized_mesh);
  const ViewpointMeasureSpheres measures =
      measure_every_viewpoint(channel, areas, analysis.view_solid_angle);
  // The projected area a_t(v) as a distribution over viewpoints: independent of --input.
  std::vector<double> area = channel.view_area;
  const double total = std::accumulate(area.begin(), area.end(), 0.0);
  for (auto& a : area) a = total > 0 ? a / total : 0.0;

  Descriptor d;
  d.settings = settings;
  d.set(SphereKind::vmi, to_floats(measures.vmi));                                // eq. (3.4)
  d.set(SphereKind::saliency, to_floats(viewpoint_saliency(channel, saliency)));  // (5.7)
  d.set(SphereKind::area, to_floats(area));
  d.set(SphereKind::entropy, to_floats(measures.entropy));      // eq. (2.8)
  d.set(SphereKind::heuristic, to_floats(measures.heuristic));  // eq. (2.7)
  d.set(SphereKind::kullback, to_floats(measures.kullback));    // eq. (2.9)
  d.set(SphereKind::unstability,
        to_floats(patch_unstability(analysis, areas, adjacency)));  // (3.10)
  if (polygon_saliency != nullptr) *polygon_saliency = std::move(saliency);
  return d;
}

Descriptor compute_descriptor(const Mesh& normalized_mesh, const ChannelSettings& settings,
                              const ProgressCallback& progress) {
  const ChannelAnalysis analysis = analyze_channel(normalized_mesh, settings, progress);
  return descriptor_from_channel(normalized_mesh, analysis, settings);
}

}  // namespace vp
