// viewpoint saliency: polygonal mutual information, mesh saliency and viewpoint saliency (ch. 5).
#include <algorithm>
#include <cstdio>
#include <numeric>

#include "channel/reversed_channel.h"
#include "command.h"
#include "json_output.h"
#include "saliency/mesh_saliency.h"
#include "view_options.h"

namespace vp::cli {

namespace {

int run(const std::vector<std::string>& raw) {
  const Arguments args(raw, with_channel_options({"neighbours"}), {"json"});
  args.expect_positional(1, 1);
  const Neighbourhood neighbourhood = saliency_neighbourhood(args);
  const PreparedMesh mesh = prepare_mesh(args.positional()[0], args);
  const auto neighbours = saliency_neighbours(neighbourhood, mesh.normalized);
  const ChannelAnalysis analysis = analyze_from_options(mesh, args);
  const ViewpointChannel& channel = analysis.channel;
  const std::vector<double> pmi = polygonal_mutual_information(channel);
  const std::vector<double> saliency = mesh_saliency(channel, neighbours);
  const std::vector<double> per_viewpoint = viewpoint_saliency(channel, saliency);

  if (args.has("json")) {
    print_json({{"pmi", pmi}, {"saliency", saliency}, {"viewpoint_saliency", per_viewpoint}});
    return 0;
  }
  const auto most = std::max_element(per_viewpoint.begin(), per_viewpoint.end());
  const auto least = std::min_element(per_viewpoint.begin(), per_viewpoint.end());
  std::printf("%s: %zu triangles, mean saliency %.5f, max %.5f\n", mesh.path.c_str(),
              saliency.size(),
              saliency.empty() ? 0.0
                               : std::accumulate(saliency.begin(), saliency.end(), 0.0) /
                                     static_cast<double>(saliency.size()),
              saliency.empty() ? 0.0 : *std::max_element(saliency.begin(), saliency.end()));
  std::printf("most salient viewpoint  %zu  S(v) %.5f\nleast salient viewpoint %zu  S(v) %.5f\n",
              static_cast<std::size_t>(most - per_viewpoint.begin()), *most,
              static_cast<std::size_t>(least - per_viewpoint.begin()), *least);
  return 0;
}

}  // namespace

extern const Command saliency_command{
    "saliency", "saliency MESH [--neighbours edge|vertex] [channel options] [--json]",
    "polygonal mutual information, mesh saliency and viewpoint saliency", run};

}  // namespace vp::cli
