#pragma once
// The descriptor of a mesh (thesis 7.1): VMI sphere I(v,O) (3.4) and saliency sphere S(v) (5.7)
// from the viewpoint channel of the normalized mesh.
#include "channel/channel_analysis.h"
#include "mesh/mesh.h"
#include "similarity/descriptor.h"

namespace vp {

/// Descriptor of a mesh already normalized to the unit sphere (normalize_to_unit_sphere).
Descriptor compute_descriptor(const Mesh& normalized_mesh, const ChannelSettings& settings,
                              const ProgressCallback& progress = {});

/// The same from a channel already computed with `settings` (mesh saliency needs the mesh's
/// edge adjacency).
Descriptor descriptor_from_channel(const Mesh& normalized_mesh, const ViewpointChannel& channel,
                                   const ChannelSettings& settings);

}  // namespace vp
