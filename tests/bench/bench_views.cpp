// Selection, saliency and ambient occlusion benchmark (thesis ch. 4-6): six best views at the
// thesis's settings, mesh saliency, information-theoretic AO of both estimators against a
// 2560x1920 image reference, and per-vertex AO on a ~1M-triangle mesh (time, peak memory).
//
// usage: bench_views [--ao-viewpoints N] [--only views|ao|million]
// (the AO comparison uses 162 viewpoints unless told; --only runs one part)
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "bench_support.h"
#include "channel/channel_analysis.h"
#include "mesh/adjacency.h"
#include "mesh/bounding_sphere.h"
#include "mesh/load_mesh.h"
#include "mesh/procedural.h"
#include "mesh/subdivide.h"
#include "occlusion/embree_ray_caster.h"
#include "occlusion/information_ambient_occlusion.h"
#include "saliency/mesh_saliency.h"
#include "selection/best_views.h"

namespace {

using namespace vp;

ChannelSettings settings_of(std::size_t viewpoints, Estimator estimator, int width, int height,
                            int samples = 16) {
  ChannelSettings settings;
  settings.viewpoints = viewpoints;
  settings.visibility.estimator = estimator;
  settings.visibility.width = width;
  settings.visibility.height = height;
  settings.visibility.object_samples = samples;
  return settings;
}

void best_views_and_saliency(const std::string& name, const Mesh& mesh) {
  double start = bench::now_seconds();
  const ChannelAnalysis analysis =
      analyze_channel(mesh, settings_of(642, Estimator::image, 640, 480));
  const double channel_seconds = bench::now_seconds() - start;
  start = bench::now_seconds();
  const BestViewSelection six = select_best_views(analysis.channel, {6, 0.0});
  const double selection_seconds = bench::now_seconds() - start;
  std::printf("%s: %zu triangles, 642 viewpoints x 640x480\n", name.c_str(), mesh.triangles.size());
  std::printf("  channel %.2f s, six best views %.3f s (thesis: 36-77 s for both)\n",
              channel_seconds, selection_seconds);
  std::printf("  view  id    VMI merged  ratio\n");
  for (std::size_t k = 0; k < six.views.size(); ++k) {
    std::printf("  %4zu %4u  %10.3f  %6.3f\n", k + 1, six.views[k].id, six.views[k].vmi_merged,
                six.views[k].ratio);
  }
  start = bench::now_seconds();
  const auto neighbours = edge_adjacent_triangles(mesh);
  const std::vector<double> saliency = mesh_saliency(analysis.channel, neighbours);
  const std::vector<double> per_viewpoint = viewpoint_saliency(analysis.channel, saliency);
  const double saliency_seconds = bench::now_seconds() - start;
  start = bench::now_seconds();
  const BestViewSelection salient = select_best_views(
      analysis.channel, {6, 0.0}, extended_target_distribution(analysis.channel, saliency));
  const double salient_seconds = bench::now_seconds() - start;
  std::printf("  mesh + viewpoint saliency %.3f s; saliency-driven six views %.3f s (ratio %.3f)\n",
              saliency_seconds, salient_seconds, salient.views.back().ratio);
}

struct AoRun {
  std::vector<double> vertex_ao;
  double seconds = 0;
};

AoRun information_ao(const Mesh& mesh, const ChannelSettings& settings) {
  const double start = bench::now_seconds();
  const ChannelAnalysis analysis = analyze_channel(mesh, settings);
  AoRun run;
  run.vertex_ao =
      area_weighted_vertex_values(mesh, information_ambient_occlusion(analysis.channel));
  run.seconds = bench::now_seconds() - start;
  return run;
}

double rms_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum / static_cast<double>(a.size()));
}

void ao_estimators(const std::string& name, const Mesh& mesh, std::size_t viewpoints) {
  std::printf("%s: IT ambient occlusion per vertex, %zu triangles, %zu viewpoints\n", name.c_str(),
              mesh.triangles.size(), viewpoints);
  const AoRun reference =
      information_ao(mesh, settings_of(viewpoints, Estimator::image, 2560, 1920));
  std::printf("  reference image 2560x1920   %7.2f s\n", reference.seconds);
  struct Case {
    const char* label;
    ChannelSettings settings;
  };
  const Case cases[] = {
      {"image 640x480   ", settings_of(viewpoints, Estimator::image, 640, 480)},
      {"image 1280x960  ", settings_of(viewpoints, Estimator::image, 1280, 960)},
      {"object 4 samples", settings_of(viewpoints, Estimator::object, 640, 480, 4)},
      {"object 16 samples", settings_of(viewpoints, Estimator::object, 640, 480, 16)},
      {"object 64 samples", settings_of(viewpoints, Estimator::object, 640, 480, 64)},
  };
  for (const Case& c : cases) {
    const AoRun run = information_ao(mesh, c.settings);
    std::printf("  %-17s  %7.2f s (%.2f of reference)  RMS error %.4f\n", c.label, run.seconds,
                run.seconds / reference.seconds,
                rms_difference(run.vertex_ao, reference.vertex_ao));
  }
  const EmbreeScene scene(mesh);
  const RayCaster cast = embree_ray_caster(scene);
  HemisphereSettings hemisphere;
  const double start = bench::now_seconds();
  const std::vector<double> classic =
      area_weighted_vertex_values(mesh, hemisphere_ambient_occlusion(mesh, cast, hemisphere));
  std::printf("  classic AO, 64 rays/triangle %.2f s (RMS difference to IT reference %.4f)\n",
              bench::now_seconds() - start, rms_difference(classic, reference.vertex_ao));
}

void million_triangles(const std::string& name, const Mesh& mesh) {
  std::printf("%s: %zu triangles, %zu vertices\n", name.c_str(), mesh.triangles.size(),
              mesh.vertices.size());
  // The image estimator: the object estimator casts #F x samples rays per viewpoint, too many here.
  bench::reset_peak_memory();
  double start = bench::now_seconds();
  const ChannelAnalysis analysis =
      analyze_channel(mesh, settings_of(642, Estimator::image, 640, 480));
  const double channel_seconds = bench::now_seconds() - start;
  start = bench::now_seconds();
  const std::vector<double> vertex_ao =
      area_weighted_vertex_values(mesh, information_ambient_occlusion(analysis.channel));
  const double ao_seconds = bench::now_seconds() - start;
  start = bench::now_seconds();
  const std::vector<double> saliency =
      mesh_saliency(analysis.channel, edge_adjacent_triangles(mesh));
  const double saliency_seconds = bench::now_seconds() - start;
  std::printf(
      "  image 640x480, 642 viewpoints: channel %.1f s, per-vertex IT AO %.2f s (%zu values), "
      "mesh saliency %.2f s, peak memory %.0f MiB (%zu nonzeros)\n",
      channel_seconds, ao_seconds, vertex_ao.size(), saliency_seconds, bench::peak_memory_mib(),
      analysis.channel.conditional.nonzero_count());
  const EmbreeScene scene(mesh);
  HemisphereSettings hemisphere;
  hemisphere.rays_per_triangle = 16;
  start = bench::now_seconds();
  const std::vector<double> classic = area_weighted_vertex_values(
      mesh, hemisphere_ambient_occlusion(mesh, embree_ray_caster(scene), hemisphere));
  std::printf("  classic AO, 16 rays/triangle: %.2f s (%zu values)\n", bench::now_seconds() - start,
              classic.size());
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // figures appear as they are measured
  std::size_t ao_viewpoints = 162;
  std::string only;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--ao-viewpoints") == 0) ao_viewpoints = std::stoul(argv[i + 1]);
    if (std::strcmp(argv[i], "--only") == 0) only = argv[i + 1];
  }
  const auto part = [&](const char* name) { return only.empty() || only == name; };
  const auto armadillo = bench::shared_data("classic/armadillo.off");
  const auto dragon = bench::shared_data("classic/ChineseDragon-10kv.off");
  if (!armadillo || !dragon) {
    std::printf("skipped: ../shared/data/classic (armadillo.off, ChineseDragon-10kv.off) absent\n");
  } else {
    const Mesh armadillo_mesh = normalize_to_unit_sphere(load_mesh_file(*armadillo).mesh);
    if (part("views")) {
      best_views_and_saliency("armadillo", armadillo_mesh);
      best_views_and_saliency("chinese dragon",
                              normalize_to_unit_sphere(load_mesh_file(*dragon).mesh));
    }
    if (part("ao")) ao_estimators("armadillo", armadillo_mesh, ao_viewpoints);
  }
  if (!part("million")) return 0;
  if (const auto igea = bench::shared_data("classic/igea.ply")) {
    million_triangles("igea subdivided",
                      normalize_to_unit_sphere(subdivide_midpoint(load_mesh_file(*igea).mesh)));
  } else {
    million_triangles("torus subdivided", normalize_to_unit_sphere(
                                              subdivide_midpoint(make_torus(1.0, 0.35, 500, 250))));
  }
  return 0;
}
