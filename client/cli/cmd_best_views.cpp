// viewpoint best-views: the N best views (4.1), optionally saliency-driven (5.4), with clusters and
// a contact sheet.
#include <cstdio>

#include "channel/viewpoint_measures.h"
#include "command.h"
#include "common/error.h"
#include "json_output.h"
#include "render/contact_sheet.h"
#include "render/png.h"
#include "render/render_view.h"
#include "saliency/mesh_saliency.h"
#include "selection/viewpoint_clustering.h"
#include "view_options.h"

namespace vp::cli {

namespace {

int run(const std::vector<std::string>& raw) {
  const Arguments args(
      raw, with_channel_options({"count", "ratio", "neighbours", "sheet", "size", "up-axis"}),
      {"json", "saliency", "clusters"});
  args.expect_positional(1, 1);
  const Neighbourhood neighbourhood = saliency_neighbourhood(args);
  const PreparedMesh mesh = prepare_mesh(args.positional()[0], args);
  const ChannelSettings settings = channel_settings_from(args);
  const BestViewSettings selection_settings = best_view_settings(args, settings.viewpoints);
  const auto [sheet_width, sheet_height] = picture_size(args, "size", 320, 240);
  const ChannelAnalysis analysis = analyze_from_options(mesh, args);
  const ViewpointChannel& channel = analysis.channel;

  BestViewSelection selection;
  if (args.has("saliency")) {
    const std::vector<double> saliency =
        mesh_saliency(channel, saliency_neighbours(neighbourhood, mesh.normalized));
    selection = select_best_views(channel, selection_settings,
                                  extended_target_distribution(channel, saliency));
  } else {
    selection = select_best_views(channel, selection_settings);
  }
  const std::vector<std::uint32_t> ids = selected_ids(selection);
  if (ids.empty()) throw Error(ErrorCode::bad_input, "no viewpoint sees the mesh");

  if (const auto sheet = args.value("sheet")) {
    const EmbreeScene scene(mesh.normalized);
    const Vec3 up = up_vector(picture_up_axis(args, mesh.loaded.format));
    std::vector<Image> views;
    for (const std::uint32_t id : ids) {
      const Camera camera =
          make_viewpoint_camera(analysis.sphere.positions[id], sheet_width, sheet_height, 1.0, up);
      views.push_back(render_view(mesh.normalized, scene, camera));
    }
    write_png(contact_sheet(views, 3), *sheet);
  }

  const double total_information = channel_totals(channel).I_VO;
  if (args.has("json")) {
    nlohmann::json views = nlohmann::json::array();
    for (const auto& view : selection.views) {
      views.push_back({{"id", view.id},
                       {"position", vec3_json(analysis.sphere.positions[view.id])},
                       {"vmi", view.vmi},
                       {"vmi_merged", view.vmi_merged},
                       {"ratio", view.ratio}});
    }
    nlohmann::json document{{"mesh", mesh_json(mesh)},
                            {"settings", settings_json(settings)},
                            {"views", views},
                            {"I_VO", total_information}};
    if (args.has("saliency")) document["I_VO_saliency"] = selection.total;
    if (args.has("clusters")) document["clusters"] = cluster_viewpoints(channel, ids);
    print_json(document);
    return 0;
  }
  std::printf("%s: %zu best views%s (I(V,O) = %.4f bits)\n", mesh.path.c_str(), ids.size(),
              args.has("saliency") ? ", saliency-driven" : "", total_information);
  std::printf("  #  viewpoint        VMI   merged   ratio\n");
  for (std::size_t k = 0; k < selection.views.size(); ++k) {
    const auto& view = selection.views[k];
    std::printf("%3zu  %9u  %9.4f %8.4f %7.4f\n", k + 1, view.id, view.vmi, view.vmi_merged,
                view.ratio);
  }
  if (args.has("clusters")) {
    const auto clusters = cluster_viewpoints(channel, ids);
    std::vector<std::size_t> sizes(ids.size(), 0);
    for (const auto c : clusters) ++sizes[c];
    std::printf("cluster sizes:");
    for (const auto s : sizes) std::printf(" %zu", s);
    std::printf("\n");
  }
  return 0;
}

}  // namespace

extern const Command best_views_command{
    "best-views",
    "best-views MESH [--count 6] [--ratio 0.1] [--saliency] [--neighbours edge|vertex] "
    "[--clusters] "
    "[--sheet views.png] [--size 320x240] [--up-axis +X|-X|+Y|-Y|+Z|-Z] [channel options] "
    "[--json]",
    "the N most representative views by greedy VMI merging (optionally saliency-driven)", run};

}  // namespace vp::cli
