// The stages of the server's ingestion (ingest_mesh) that `viewpoint analyze` does not run, timed
// one by one on a real mesh at the defaults (642 viewpoints, 640x480): best views (4.1), guided and
// exploratory tours (4.2), the thumbnail and the per-vertex fields, beside the channel they share.
// Prints the chosen viewpoints and their VMI-ratios in full precision, so two builds' selections
// can be compared line by line.
//
// usage: bench_ingest_stages MESH
#include <cstdio>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "bench_support.h"
#include "channel/reversed_channel.h"
#include "mesh/bounding_sphere.h"
#include "mesh/load_mesh.h"
#include "occlusion/information_ambient_occlusion.h"
#include "pipeline/ingest.h"
#include "selection/best_views.h"
#include "selection/tours.h"

namespace {

using namespace vp;

double timed(const char* stage, const std::function<void()>& work) {
  const double start = bench::now_seconds();
  work();
  const double seconds = bench::now_seconds() - start;
  std::printf("  %-28s %8.3f s\n", stage, seconds);
  return seconds;
}

void print_path(const char* name, std::span<const std::uint32_t> path,
                std::span<const double> ratio) {
  std::printf("%s (%zu):", name, path.size());
  for (std::size_t k = 0; k < path.size(); ++k) std::printf(" %u:%.17g", path[k], ratio[k]);
  std::printf("\n");
}

void run(const std::string& path) {
  const IngestSettings settings;
  const Mesh mesh = normalize_to_unit_sphere(load_mesh_file(path, settings.load).mesh);
  std::printf("%s: %zu triangles, %zu viewpoints x %dx%d\n", path.c_str(), mesh.triangles.size(),
              settings.channel.viewpoints, settings.channel.visibility.width,
              settings.channel.visibility.height);
  ChannelAnalysis analysis;
  timed("channel", [&] { analysis = analyze_channel(mesh, settings.channel); });
  std::printf("  (%zu entries in p(O|V))\n", analysis.channel.conditional.nonzero_count());

  BestViewSelection selection;
  Tour guided, exploratory;
  std::vector<BestView> views;
  double extra = 0;
  extra += timed("best views", [&] {
    selection = select_best_views(
        analysis.channel,
        {static_cast<std::size_t>(settings.best_view_count), settings.best_view_ratio});
  });
  std::vector<std::uint32_t> best;
  for (const SelectedView& view : selection.views) {
    best.push_back(view.id);
    views.push_back({view.id, analysis.sphere.positions[view.id], view.vmi_merged, view.ratio});
  }
  extra +=
      timed("guided tour", [&] { guided = guided_tour(analysis.channel, analysis.sphere, best); });
  extra += timed("exploratory tour", [&] {
    ExploratoryTourSettings tour_settings;
    tour_settings.ratio_threshold = settings.best_view_ratio;
    exploratory = exploratory_tour(analysis.channel, analysis.sphere, tour_settings);
  });
  extra += timed("thumbnail", [&] {
    (void)render_thumbnail(mesh, views, UpAxis::plus_y, settings.thumbnail_size);
  });
  extra += timed("per-vertex AO and PMI", [&] {
    const std::vector<double> pmi = polygonal_mutual_information(analysis.channel);
    (void)area_weighted_vertex_values(
        mesh, ambient_occlusion_from_information(pmi, analysis.channel.p_o));
    (void)area_weighted_vertex_values(mesh, pmi);
  });
  std::printf("  %-28s %8.3f s\n", "all of the above", extra);

  std::printf("best views (%zu):", selection.views.size());
  for (const SelectedView& view : selection.views) {
    std::printf(" %u:%.17g:%.17g", view.id, view.vmi_merged, view.ratio);
  }
  std::printf("\n");
  print_path("guided", guided.path, guided.ratio);
  print_path("exploratory", exploratory.path, exploratory.ratio);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: bench_ingest_stages MESH\n");
    return 2;
  }
  run(argv[1]);
  return 0;
}
