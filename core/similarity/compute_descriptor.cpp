#include "similarity/compute_descriptor.h"

#include "channel/viewpoint_measures.h"
#include "mesh/adjacency.h"
#include "saliency/mesh_saliency.h"

namespace vp {

Descriptor descriptor_from_channel(const Mesh& normalized_mesh, const ViewpointChannel& channel,
                                   const ChannelSettings& settings) {
  Descriptor d;
  d.settings = settings;
  const std::vector<double> vmi = all_viewpoint_mutual_information(channel);  // eq. (3.4)
  const std::vector<double> polygon_saliency =
      mesh_saliency(channel, edge_adjacent_triangles(normalized_mesh));                // eq. (5.6)
  const std::vector<double> saliency = viewpoint_saliency(channel, polygon_saliency);  // eq. (5.7)
  d.vmi.assign(vmi.begin(), vmi.end());
  d.saliency.assign(saliency.begin(), saliency.end());
  return d;
}

Descriptor compute_descriptor(const Mesh& normalized_mesh, const ChannelSettings& settings,
                              const ProgressCallback& progress) {
  const ChannelAnalysis analysis = analyze_channel(normalized_mesh, settings, progress);
  return descriptor_from_channel(normalized_mesh, analysis.channel, settings);
}

}  // namespace vp
