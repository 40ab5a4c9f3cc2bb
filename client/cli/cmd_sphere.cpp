// viewpoint sphere: a measure on the viewpoint sphere as a picture, with the best views marked.
#include <cstdio>

#include <tbb/parallel_for.h>

#include "channel/patch_unstability.h"
#include "channel/viewpoint_measures.h"
#include "command.h"
#include "json_output.h"
#include "mesh/adjacency.h"
#include "render/png.h"
#include "render/sphere_map.h"
#include "saliency/mesh_saliency.h"
#include "view_options.h"

namespace vp::cli {

namespace {

struct Measure {
  std::vector<double> values;
  MeasureSense sense;
};

Measure measure_values(const std::string& name, const ChannelAnalysis& analysis, const Mesh& mesh,
                       Neighbourhood neighbourhood) {
  const ViewpointChannel& channel = analysis.channel;
  const std::size_t count = channel.viewpoint_count();
  if (name == "saliency") {
    return {viewpoint_saliency(channel,
                               mesh_saliency(channel, saliency_neighbours(neighbourhood, mesh))),
            MeasureSense::higher_is_better};
  }
  if (name == "vmi")
    return {all_viewpoint_mutual_information(channel), MeasureSense::lower_is_better};
  const std::vector<double> areas = triangle_areas(mesh);
  if (name == "unstability") {  // as `analyze` and the descriptor give it (on patches)
    return {patch_unstability(analysis, areas, edge_adjacent_triangles(mesh)),
            MeasureSense::lower_is_better};
  }
  std::vector<double> values(count);
  tbb::parallel_for(std::size_t{0}, count, [&](std::size_t v) {
    if (name == "ve") {
      values[v] = viewpoint_entropy(channel, v);
    } else if (name == "vkl") {
      values[v] = viewpoint_kullback_leibler(channel, v, areas);
    } else {
      values[v] = heuristic_measure(channel, v, analysis.view_solid_angle);
    }
  });
  // VE and HM are best when high (2.7, 2.8); VKL and unstability when low (2.9, 3.10).
  const bool higher = name == "ve" || name == "hm";
  return {values, higher ? MeasureSense::higher_is_better : MeasureSense::lower_is_better};
}

int run(const std::vector<std::string>& raw) {
  const Arguments args(
      raw, with_channel_options({"measure", "out", "size", "count", "neighbours", "up-axis"}),
      {"json"});
  args.expect_positional(1, 1);
  const auto out = args.value("out");
  if (!out) throw UsageError("--out map.png is required");
  const std::string name = args.value_or("measure", "vmi");
  if (name != "vmi" && name != "ve" && name != "vkl" && name != "hm" && name != "saliency" &&
      name != "unstability") {
    throw UsageError("--measure must be vmi, ve, vkl, hm, saliency or unstability, got '" + name +
                     "'");
  }
  const Neighbourhood neighbourhood = saliency_neighbourhood(args);
  const ChannelSettings settings = channel_settings_from(args);
  const int size = static_cast<int>(args.integer_or("size", 320, 16, 4096));
  const auto marks = static_cast<std::size_t>(
      args.integer_or("count", 6, 0, static_cast<long>(settings.viewpoints)));
  const PreparedMesh mesh = prepare_mesh(args.positional()[0], args);
  const ChannelAnalysis analysis = analyze_from_options(mesh, args);
  const Measure measure = measure_values(name, analysis, mesh.normalized, neighbourhood);
  const std::vector<std::uint32_t> marked =
      marks > 0 ? selected_ids(select_best_views(analysis.channel, {marks, 0.0}))
                : std::vector<std::uint32_t>{};
  const UpAxis up = picture_up_axis(args, mesh.loaded.format);
  write_png(render_sphere_map(analysis.sphere, measure.values, measure.sense, marked, size,
                              up_vector(up)),
            *out);

  if (args.has("json")) {
    print_json({{"out", *out}, {"measure", name}, {"values", measure.values}, {"marked", marked}});
  } else {
    std::printf("%s: %s sphere -> %s (%dx%d), %zu best views marked\n", mesh.path.c_str(),
                name.c_str(), out->c_str(), 2 * size, size, marked.size());
  }
  return 0;
}

}  // namespace

extern const Command sphere_command{
    "sphere",
    "sphere MESH --measure vmi|ve|vkl|hm|saliency|unstability --out map.png [--size 320] "
    "[--count 6] [--up-axis +X|-X|+Y|-Y|+Z|-Z] [channel options] [--json]",
    "a viewpoint measure on the sphere as a PNG (red best, blue worst), best views marked", run};

}  // namespace vp::cli
