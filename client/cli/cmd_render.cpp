// viewpoint render: a shaded picture of the mesh from one viewpoint, optionally coloured by a
// field.
#include <cstdio>

#include "channel/reversed_channel.h"
#include "command.h"
#include "common/error.h"
#include "json_output.h"
#include "occlusion/information_ambient_occlusion.h"
#include "render/png.h"
#include "render/render_view.h"
#include "saliency/mesh_saliency.h"
#include "view_options.h"

namespace vp::cli {

namespace {

int run(const std::vector<std::string>& raw) {
  const Arguments args(
      raw, with_channel_options({"viewpoint", "out", "color", "size", "neighbours", "up-axis"}),
      {"json"});
  args.expect_positional(1, 1);
  const auto out = args.value("out");
  if (!out) throw UsageError("--out view.png is required");
  const std::string which = args.value_or("viewpoint", "best");
  const std::string color = args.value_or("color", "none");
  if (color != "none" && color != "saliency" && color != "ao" && color != "pmi") {
    throw UsageError("--color must be saliency, ao or pmi, got '" + color + "'");
  }
  const Neighbourhood neighbourhood = saliency_neighbourhood(args);
  const ChannelSettings settings = channel_settings_from(args);
  std::optional<std::uint32_t> viewpoint;
  if (which != "best") {
    const long id = args.integer_or("viewpoint", 0, 0, static_cast<long>(settings.viewpoints) - 1);
    viewpoint = static_cast<std::uint32_t>(id);
  }
  const auto [width, height] = picture_size(args, "size", 640, 480);
  const PreparedMesh mesh = prepare_mesh(args.positional()[0], args);
  const Mesh& normalized = mesh.normalized;
  const UpAxis up = picture_up_axis(args, mesh.loaded.format);

  // The channel only when the best view or a field is asked for.
  std::optional<ChannelAnalysis> analysis;
  if (!viewpoint || color != "none") analysis = analyze_from_options(mesh, args);
  const ViewpointSphere sphere =
      analysis ? analysis->sphere
               : make_viewpoint_sphere(level_for_viewpoint_count(settings.viewpoints),
                                       settings.sphere_radius);
  if (!viewpoint) {
    const auto best = select_best_views(analysis->channel, {1, 0.0});
    if (best.views.empty()) throw Error(ErrorCode::bad_input, "no viewpoint sees the mesh");
    viewpoint = best.views[0].id;
  }

  RenderOptions options;
  std::vector<double> vertex_values;
  if (color == "saliency") {
    vertex_values = area_weighted_vertex_values(
        normalized,
        mesh_saliency(analysis->channel, saliency_neighbours(neighbourhood, normalized)));
  } else if (color == "pmi") {
    vertex_values =
        area_weighted_vertex_values(normalized, polygonal_mutual_information(analysis->channel));
  } else if (color == "ao") {
    vertex_values =
        area_weighted_vertex_values(normalized, information_ambient_occlusion(analysis->channel));
    options.color_map = ColorMap::grey;
    options.shade = false;  // the occlusion is the shading
  }
  options.vertex_values = vertex_values;
  const EmbreeScene scene(normalized);
  const Camera camera =
      make_viewpoint_camera(sphere.positions[*viewpoint], width, height, 1.0, up_vector(up));
  write_png(render_view(normalized, scene, camera, options), *out);

  if (args.has("json")) {
    print_json({{"out", *out},
                {"viewpoint", *viewpoint},
                {"position", vec3_json(sphere.positions[*viewpoint])},
                {"width", width},
                {"height", height},
                {"color", color},
                {"up_axis", up_axis_name(up)}});
  } else {
    std::printf("%s: viewpoint %u -> %s (%dx%d)\n", mesh.path.c_str(), *viewpoint, out->c_str(),
                width, height);
  }
  return 0;
}

}  // namespace

extern const Command render_command{
    "render",
    "render MESH --viewpoint ID|best --out view.png [--color saliency|ao|pmi] [--size 640x480] "
    "[--up-axis +X|-X|+Y|-Y|+Z|-Z] [channel options] [--json]",
    "a shaded PNG of the mesh from a viewpoint, optionally coloured by saliency, AO or PMI", run};

}  // namespace vp::cli
