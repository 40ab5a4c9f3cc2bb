#pragma once
// The first stages in one call: normalized mesh -> viewpoint sphere -> projected areas -> channel.
#include "channel/channel.h"
#include "mesh/mesh.h"
#include "sphere/viewpoint_sphere.h"
#include "visibility/visibility.h"

namespace vp {

struct ChannelSettings {
  std::size_t viewpoints = 642;  ///< 12, 42, 162, 642 or 2562 (icosphere levels 0..4)
  double sphere_radius = 3.0;
  VisibilitySettings visibility;
  InputDistribution input = InputDistribution::area;
};

struct ChannelAnalysis {
  ViewpointSphere sphere;
  ViewpointChannel channel;
  double view_solid_angle = 0;  ///< solid angle of one camera image, for HM (2.7)
};

/// Computes the channel of a mesh already normalized to the unit sphere.
ChannelAnalysis analyze_channel(const Mesh& normalized_mesh, const ChannelSettings& settings,
                                const ProgressCallback& progress = {});

}  // namespace vp
