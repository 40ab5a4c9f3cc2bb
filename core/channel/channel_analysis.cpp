#include "channel/channel_analysis.h"

namespace vp {

ChannelAnalysis analyze_channel(const Mesh& normalized_mesh, const ChannelSettings& settings,
                                const ProgressCallback& progress) {
  ChannelAnalysis out;
  out.sphere =
      make_viewpoint_sphere(level_for_viewpoint_count(settings.viewpoints), settings.sphere_radius);
  ProjectedAreas areas =
      compute_projected_areas(normalized_mesh, out.sphere, settings.visibility, progress);
  out.view_solid_angle = areas.view_solid_angle;
  out.channel = make_channel(std::move(areas), settings.input);
  return out;
}

}  // namespace vp
