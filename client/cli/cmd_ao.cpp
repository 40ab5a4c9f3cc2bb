// viewpoint ao: information-theoretic ambient occlusion (ch. 6), or classic ambient occlusion and
// obscurances by hemisphere rays (2.3) for comparison; per triangle and per vertex, optionally as
// PLY.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "channel/viewpoint_measures.h"
#include "command.h"
#include "json_output.h"
#include "mesh/write_mesh.h"
#include "occlusion/embree_ray_caster.h"
#include "occlusion/information_ambient_occlusion.h"
#include "render/png.h"
#include "view_options.h"

namespace vp::cli {

namespace {

std::uint8_t to_byte(double x) {
  return static_cast<std::uint8_t>(std::lround(255 * std::clamp(x, 0.0, 1.0)));
}

/// Per-vertex colours from per-triangle colours, each channel area-weighted.
std::vector<Rgb> vertex_colors(const Mesh& mesh, const std::vector<Rgb>& per_triangle) {
  std::vector<Rgb> colors(mesh.vertices.size());
  std::vector<double> channel(per_triangle.size());
  for (int a = 0; a < 3; ++a) {
    for (std::size_t t = 0; t < per_triangle.size(); ++t) channel[t] = per_triangle[t][a];
    const std::vector<double> at_vertices = area_weighted_vertex_values(mesh, channel);
    for (std::size_t v = 0; v < colors.size(); ++v) colors[v][a] = at_vertices[v];
  }
  return colors;
}

int run(const std::vector<std::string>& raw) {
  const Arguments args(
      raw,
      with_channel_options({"method", "rays", "dmax", "best-views", "rest", "environment", "out"}),
      {"json"});
  args.expect_positional(1, 1);
  const std::string method = args.value_or("method", "it");
  if (method != "it" && method != "classic" && method != "obscurance") {
    throw UsageError("--method must be it, classic or obscurance, got '" + method + "'");
  }
  if (method != "it" && (args.has("best-views") || args.has("environment"))) {
    throw UsageError("--best-views and --environment apply to --method it only");
  }
  HemisphereSettings hemisphere;
  hemisphere.rays_per_triangle = static_cast<int>(args.integer_or("rays", 64, 1, 1 << 16));
  // dmax is in the units of the normalized mesh (bounding sphere of radius 1).
  const double dmax = args.number_or("dmax", 0.5, 1e-6, 1e6);
  const PreparedMesh mesh = prepare_mesh(args.positional()[0], args);
  const Mesh& normalized = mesh.normalized;

  std::vector<double> triangle_ao;
  std::vector<Rgb> vertex_color_ao;
  if (method == "it") {
    const ChannelSettings settings = channel_settings_from(args);
    const long best = args.integer_or("best-views", 0, 0, static_cast<long>(settings.viewpoints));
    const double rest = args.number_or("rest", 0.01, 0.0, 1.0);
    std::optional<Image> environment;
    if (const auto path = args.value("environment")) environment = read_png(*path);
    ChannelAnalysis analysis = analyze_from_options(mesh, args);
    if (best > 0) {
      // Viewpoint importance (6.2.1): weight 1 on the k best views, `rest` elsewhere.
      const auto ids =
          selected_ids(select_best_views(analysis.channel, {static_cast<std::size_t>(best), 0.0}));
      analysis.channel =
          with_input_distribution(std::move(analysis.channel),
                                  view_importance(analysis.channel.viewpoint_count(), ids, rest));
    }
    triangle_ao = information_ambient_occlusion(analysis.channel);
    if (environment) {
      const std::vector<Rgb> colors = equirectangular_viewpoint_colors(
          analysis.sphere, environment->width, environment->height, environment->rgb);
      vertex_color_ao =
          vertex_colors(normalized, color_ambient_occlusion(analysis.channel, colors));
    }
  } else {
    const EmbreeScene scene(normalized);
    const RayCaster cast = embree_ray_caster(scene);
    triangle_ao = method == "classic" ? hemisphere_ambient_occlusion(normalized, cast, hemisphere)
                                      : obscurances(normalized, cast, hemisphere, dmax);
  }
  const std::vector<double> vertex_ao = area_weighted_vertex_values(normalized, triangle_ao);

  if (const auto out = args.value("out")) {
    std::vector<Rgb8> colors(vertex_ao.size());
    for (std::size_t v = 0; v < colors.size(); ++v) {
      if (vertex_color_ao.empty()) {
        const std::uint8_t g = to_byte(vertex_ao[v]);
        colors[v] = {g, g, g};
      } else {
        colors[v] = {to_byte(vertex_color_ao[v][0]), to_byte(vertex_color_ao[v][1]),
                     to_byte(vertex_color_ao[v][2])};
      }
    }
    write_ply(mesh.loaded.mesh, *out, colors, vertex_ao);
  }

  if (args.has("json")) {
    nlohmann::json document{
        {"method", method}, {"triangle_ao", triangle_ao}, {"vertex_ao", vertex_ao}};
    if (!vertex_color_ao.empty()) document["vertex_color_ao"] = vertex_color_ao;
    print_json(document);
    return 0;
  }
  const auto [low, high] = std::minmax_element(vertex_ao.begin(), vertex_ao.end());
  double mean = 0;
  for (const double a : vertex_ao) mean += a;
  std::printf("%s: %s ambient occlusion, %zu triangles, vertex values %.3f..%.3f (mean %.3f)\n",
              mesh.path.c_str(), method.c_str(), triangle_ao.size(), *low, *high,
              mean / static_cast<double>(std::max<std::size_t>(vertex_ao.size(), 1)));
  return 0;
}

}  // namespace

extern const Command ao_command{
    "ao",
    "ao MESH [--method it|classic|obscurance] [--rays 64] [--dmax 0.5] [--best-views K] [--rest "
    "0.01] "
    "[--environment sky.png] [--out model.ply] [channel options] [--json]",
    "ambient occlusion per triangle and vertex: information-theoretic, classic or obscurances",
    run};

}  // namespace vp::cli
