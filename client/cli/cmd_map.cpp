// viewpoint map MESH... --out report.{html,svg,png,json,csv}: the dissimilarity map of thesis figs.
// 7.4-7.9 for the given meshes.
#include <algorithm>
#include <cstdio>
#include <fstream>

#include "command.h"
#include "common/error.h"
#include "render/png.h"
#include "render/render_view.h"
#include "report/html_report.h"
#include "similarity_cli.h"
#include "view_options.h"
#include "visibility/camera.h"

namespace vp::cli {

namespace {

constexpr int thumbnail_size = 128;

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw Error(ErrorCode::bad_input, "cannot write " + path.string());
}

// A picture of the model from its best view: the viewpoint of least VMI (3.4).
std::vector<std::uint8_t> best_view_thumbnail(const std::filesystem::path& path,
                                              const Descriptor& descriptor, const Arguments& args) {
  const PreparedMesh mesh = prepare_mesh(path, args);
  const ViewpointSphere sphere =
      make_viewpoint_sphere(descriptor.sphere_level(), descriptor.settings.sphere_radius);
  const auto vmi = descriptor.sphere(SphereKind::vmi);
  const auto best =
      static_cast<std::size_t>(std::min_element(vmi.begin(), vmi.end()) - vmi.begin());
  const EmbreeScene scene(mesh.normalized);
  const Camera camera =
      make_viewpoint_camera(sphere.positions[best], thumbnail_size, thumbnail_size, 1.0,
                            up_vector(picture_up_axis(args, mesh.loaded.format)));
  return encode_png(render_view(mesh.normalized, scene, camera));
}

nlohmann::json matrices_json(const std::vector<std::string>& names,
                             const DissimilarityMatrices& m) {
  return {{"names", names},
          {"d", m.d},
          {"d_vmi", m.sphere(SphereKind::vmi)},
          {"d_saliency", m.sphere(SphereKind::saliency)}};
}

int run(const std::vector<std::string>& raw) {
  auto value_options = similarity_value_options();
  value_options.insert("out");
  value_options.insert("up-axis");
  const Arguments args(raw, value_options, similarity_switches());
  args.expect_positional(2);
  const SimilaritySettings settings = similarity_settings_from(args);
  const std::vector<std::string>& names = args.positional();
  const std::vector<std::filesystem::path> paths(names.begin(), names.end());
  const std::vector<std::string> outputs = args.values("out");
  for (const auto& out : outputs) {
    const auto ext = std::filesystem::path(out).extension();
    if (ext != ".html" && ext != ".svg" && ext != ".png" && ext != ".json" && ext != ".csv") {
      throw UsageError("--out must end in .html, .svg, .png, .json or .csv, got '" + out + "'");
    }
  }
  const auto descriptors = descriptors_of_files(paths, args);
  const Comparer comparer(sphere_level_of(args), settings);
  const DissimilarityMatrices m =
      dissimilarity_matrices(comparer, descriptors, 0, terminal_progress("registration"));

  const std::string title =
      "Combined dissimilarity (" + sphere_weights_text(settings.weights) + ")";
  for (const auto& out : outputs) {
    const auto ext = std::filesystem::path(out).extension();
    if (ext == ".json") {
      write_text(out, matrices_json(names, m).dump() + "\n");
    } else if (ext == ".csv") {
      write_text(out, dissimilarity_csv(names, m.d));
    } else if (ext == ".svg") {
      write_text(out, dissimilarity_map_svg(names, m.d, title));
    } else if (ext == ".png") {
      const int cell = std::max(4, 512 / static_cast<int>(names.size()));
      write_png(dissimilarity_map_image(names, m.d, title, cell).image, out);
    } else {
      std::vector<ReportModel> models;
      for (std::size_t i = 0; i < paths.size(); ++i) {
        models.push_back({names[i], best_view_thumbnail(paths[i], descriptors[i], args)});
      }
      write_text(out, similarity_report_html(models, {m.d, m.sphere(SphereKind::vmi),
                                                      m.sphere(SphereKind::saliency)}));
    }
  }
  if (args.has("json")) {
    print_json(matrices_json(names, m));
    return 0;
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    std::size_t nearest = i == 0 ? 1 : 0;
    for (std::size_t j = 0; j < names.size(); ++j) {
      if (j != i && m.d[i][j] < m.d[i][nearest]) nearest = j;
    }
    std::printf("%s: nearest %s (D %.4g)\n", names[i].c_str(), names[nearest].c_str(),
                m.d[i][nearest]);
  }
  for (const auto& out : outputs) std::printf("wrote %s\n", out.c_str());
  return 0;
}

}  // namespace

extern const Command map_command{
    "map",
    "map MESH MESH... [--out report.html|.svg|.png|.json|.csv]... [--cache FILE] "
    "[--search so3|thesis] [--weights vmi:0.5,...] [--viewpoints 642] "
    "[--up-axis +X|-X|+Y|-Y|+Z|-Z] [--json]",
    "dissimilarity map of several meshes (VMI, saliency, combined) with nearest models", run};

}  // namespace vp::cli
