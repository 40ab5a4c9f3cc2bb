#pragma once
// The descriptor of a mesh (thesis 7.1): every sphere of viewpoint values the channel of the
// normalized mesh gives (VMI (3.4), saliency (5.7), projected area, VE (2.8), HM (2.7), VKL
// (2.9), unstability (3.10)). The one function the CLI, `eval`, the pipeline and the server use.
#include "channel/channel_analysis.h"
#include "mesh/mesh.h"
#include "similarity/descriptor.h"

namespace vp {

/// Descriptor of a mesh already normalized to the unit sphere (normalize_to_unit_sphere).
Descriptor compute_descriptor(const Mesh& normalized_mesh, const ChannelSettings& settings,
                              const ProgressCallback& progress = {});

/// The same from a channel already computed with `settings`. When `polygon_saliency` is given it
/// receives the #F mesh saliency S(o) (5.6) the saliency sphere was made from.
Descriptor descriptor_from_channel(const Mesh& normalized_mesh, const ChannelAnalysis& analysis,
                                   const ChannelSettings& settings,
                                   std::vector<double>* polygon_saliency = nullptr);

}  // namespace vp
