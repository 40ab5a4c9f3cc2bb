// Channel benchmark (issue: foundation): 642 viewpoints x 640x480 on a ~60k and a ~1M triangle
// mesh: seconds, Mrays/s, peak memory, against a bare Embree loop casting the same rays with no
// bookkeeping, in the same run. Wall and CPU seconds are both printed: on a shared machine the CPU
// ratio is the steadier one. `bench_channel [60k|1M] [repetitions]` runs one case.
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "bench_support.h"
#include "channel/channel_analysis.h"
#include "channel/viewpoint_measures.h"
#include "mesh/bounding_sphere.h"
#include "mesh/load_mesh.h"
#include "mesh/procedural.h"
#include "mesh/subdivide.h"
#include "visibility/camera.h"
#include "visibility/embree_scene.h"
#include "visibility/tile_packet.h"

namespace {

using namespace vp;

struct Timing {
  double wall = 1e30, cpu = 1e30;
  void keep_best(double w, double c) {
    wall = std::min(wall, w);
    cpu = std::min(cpu, c);
  }
};

// The image estimator's primary rays (the same tiles and packets), counting hits only (scene build
// included, as in the channel's time).
void bare_embree_loop(const Mesh& mesh, const ViewpointSphere& sphere, int width, int height) {
  const EmbreeScene scene(mesh);
  tbb::enumerable_thread_specific<unsigned long long> hits(0ull);
  // Scheduled as the channel schedules its viewpoints: one per task.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, sphere.size(), 1), [&](const auto& range) {
    const FlushDenormals flush_denormals;
    for (std::size_t v = range.begin(); v < range.end(); ++v) {
      const Camera camera = make_viewpoint_camera(sphere.positions[v], width, height);
      unsigned long long& local = hits.local();
      trace_tiles(scene.scene(), TileRays(camera), [&](const RTCRayHit16& packet, int, int) {
        for (int lane = 0; lane < 16; ++lane)
          local += packet.hit.geomID[lane] != RTC_INVALID_GEOMETRY_ID;
      });
    }
  });
  unsigned long long total = 0;
  for (auto h : hits) total += h;
  if (total == 0) std::printf("  (bare loop saw nothing)\n");
}

template <class F>
void time_into(Timing& timing, F&& run) {
  const double wall = bench::now_seconds(), cpu = bench::process_cpu_seconds();
  run();
  timing.keep_best(bench::now_seconds() - wall, bench::process_cpu_seconds() - cpu);
}

void run_case(const std::string& name, const Mesh& raw, std::size_t viewpoints, int width,
              int height, int repetitions) {
  const Mesh mesh = normalize_to_unit_sphere(raw);
  ChannelSettings settings;
  settings.viewpoints = viewpoints;
  settings.visibility.width = width;
  settings.visibility.height = height;
  // Interleaved repetitions, best of each: the ratio stays meaningful on a busy machine.
  Timing channel, bare;
  double peak = 0, memory_before = 0;
  std::optional<ChannelAnalysis> analysis;
  for (int rep = 0; rep < repetitions; ++rep) {
    analysis.reset();
    bench::reset_peak_memory();
    memory_before = bench::peak_memory_mib();
    time_into(channel, [&] { analysis = analyze_channel(mesh, settings); });
    peak = std::max(peak, bench::peak_memory_mib());
    time_into(bare, [&] { bare_embree_loop(mesh, analysis->sphere, width, height); });
  }
  const double measures_start = bench::now_seconds();
  const ChannelTotals totals = channel_totals(analysis->channel);
  const auto vmi = all_viewpoint_mutual_information(analysis->channel);
  const double measures_seconds = bench::now_seconds() - measures_start;
  const double rays = static_cast<double>(viewpoints) * width * height;
  std::printf("%s: %zu triangles, %zu viewpoints x %dx%d = %.0f Mrays\n", name.c_str(),
              mesh.triangles.size(), viewpoints, width, height, rays / 1e6);
  std::printf("  (best of %d interleaved runs)\n", repetitions);
  std::printf("  channel   %7.2f s  %6.1f Mrays/s  %7.2f s CPU  (nonzeros %zu, I(V,O) %.4f)\n",
              channel.wall, rays / channel.wall / 1e6, channel.cpu,
              analysis->channel.conditional.nonzero_count(), totals.I_VO);
  std::printf("  bare loop %7.2f s  %6.1f Mrays/s  %7.2f s CPU\n", bare.wall,
              rays / bare.wall / 1e6, bare.cpu);
  std::printf("  ratio channel/bare %.3f wall, %.3f CPU\n", channel.wall / bare.wall,
              channel.cpu / bare.cpu);
  std::printf("  measures (totals + %zu VMI) %.3f s\n", vmi.size(), measures_seconds);
  std::printf("  peak memory %.0f MiB (process before: %.0f MiB)\n", peak, memory_before);
}

// ~60k triangles: the Stanford bunny of ../shared if present, else a procedural torus.
void run_60k(int repetitions) {
  if (const auto bunny = bench::shared_data("classic/stanford-bunny.obj")) {
    run_case("stanford-bunny", load_mesh_file(*bunny).mesh, 642, 640, 480, repetitions);
  } else {
    run_case("torus-60k", make_torus(1.0, 0.35, 250, 120), 642, 640, 480, repetitions);
  }
}

// ~1M triangles: igea subdivided once (1.07M), else a subdivided procedural torus.
void run_1m(int repetitions) {
  if (const auto igea = bench::shared_data("classic/igea.ply")) {
    run_case("igea x4", subdivide_midpoint(load_mesh_file(*igea).mesh), 642, 640, 480, repetitions);
  } else {
    run_case("torus-1M", subdivide_midpoint(make_torus(1.0, 0.35, 500, 250)), 642, 640, 480,
             repetitions);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string only = argc > 1 ? argv[1] : "";
  const int repetitions = argc > 2 ? std::max(1, std::atoi(argv[2])) : 2;
  if (only.empty() || only == "60k") run_60k(repetitions);
  if (only.empty() || only == "1M") run_1m(repetitions);
  return 0;
}
