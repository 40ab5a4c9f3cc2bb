// viewpoint analyze: the channel and every viewpoint measure of ch. 2-3.
#include <algorithm>
#include <cstdio>
#include <iostream>

#include "channel/patch_unstability.h"
#include "channel/viewpoint_measures.h"
#include "command.h"
#include "json_output.h"
#include "mesh/adjacency.h"
#include "saliency/mesh_saliency.h"

namespace vp::cli {

namespace {

int run(const std::vector<std::string>& raw) {
  const Arguments args(raw, with_channel_options({}), {"json"});
  args.expect_positional(1, 1);
  const ChannelSettings settings = channel_settings_from(args);  // usage errors before any work
  const PreparedMesh mesh = prepare_mesh(args.positional()[0], args);
  const ChannelAnalysis analysis = analyze_from_options(mesh, args);
  const ChannelTotals totals = channel_totals(analysis.channel);
  const std::vector<double> areas = triangle_areas(mesh.normalized);
  const ViewpointMeasureSpheres rows =
      measure_every_viewpoint(analysis.channel, areas, analysis.view_solid_angle);
  // Viewpoint saliency S(v,O) (5.7) from the mesh saliency over edge-adjacent triangles (5.6);
  // unstability (3.10) as the descriptor has it.
  const auto adjacency = edge_adjacent_triangles(mesh.normalized);
  const std::vector<double> saliency =
      viewpoint_saliency(analysis.channel, mesh_saliency(analysis.channel, adjacency));
  const std::vector<double> unstability = patch_unstability(analysis, areas, adjacency);

  if (args.has("json")) {
    nlohmann::json viewpoints = nlohmann::json::array();
    for (std::size_t v = 0; v < rows.vmi.size(); ++v) {
      viewpoints.push_back({{"id", v},
                            {"position", vec3_json(analysis.sphere.positions[v])},
                            {"p", analysis.channel.p_v[v]},
                            {"vmi", rows.vmi[v]},
                            {"ve", rows.entropy[v]},
                            {"vkl", rows.kullback[v]},
                            {"hm", rows.heuristic[v]},
                            {"unstability", unstability[v]},
                            {"saliency", saliency[v]}});
    }
    print_json({{"mesh", mesh_json(mesh)},
                {"settings", settings_json(settings)},
                {"channel",
                 {{"H_O", totals.H_O}, {"H_O_given_V", totals.H_O_given_V}, {"I_VO", totals.I_VO}}},
                {"viewpoints", viewpoints}});
    return 0;
  }
  const auto best = std::min_element(rows.vmi.begin(), rows.vmi.end());
  const auto worst = std::max_element(rows.vmi.begin(), rows.vmi.end());
  std::printf("%s: %zu triangles, %zu vertices (%s", mesh.path.c_str(),
              mesh.loaded.mesh.triangles.size(), mesh.loaded.mesh.vertices.size(),
              mesh.loaded.format.c_str());
  if (mesh.loaded.degenerate_dropped > 0)
    std::printf(", %zu degenerate dropped", mesh.loaded.degenerate_dropped);
  std::printf(")\n%zu viewpoints, %dx%d, input %s\n", settings.viewpoints,
              settings.visibility.width, settings.visibility.height,
              settings.input == InputDistribution::area ? "area" : "uniform");
  std::printf("H(O) = %.4f  H(O|V) = %.4f  I(V,O) = %.4f bits\n", totals.H_O, totals.H_O_given_V,
              totals.I_VO);
  std::printf("best viewpoint  %zu  VMI %.4f\nworst viewpoint %zu  VMI %.4f\n",
              static_cast<std::size_t>(best - rows.vmi.begin()), *best,
              static_cast<std::size_t>(worst - rows.vmi.begin()), *worst);
  return 0;
}

}  // namespace

extern const Command analyze_command{
    "analyze",
    "analyze MESH [--viewpoints 642] [--resolution 640x480] [--input area|uniform] "
    "[--estimator image|object] [--samples 16] [--json]",
    "the viewpoint channel and every viewpoint's VMI, VE, VKL, HM and unstability", run};

}  // namespace vp::cli
