// Channel benchmark (issue: foundation): 642 viewpoints x 640x480 on a ~60k and a ~1M triangle
// mesh: seconds, Mrays/s, peak memory, against a bare Embree loop casting the same rays with no
// bookkeeping, in the same run.
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdio>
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

namespace {

using namespace vp;

// The same primary rays as the image estimator, counting hits only (scene build included, as in the
// channel's time).
double bare_embree_seconds(const Mesh& mesh, const ViewpointSphere& sphere, int width, int height) {
  const double start = bench::now_seconds();
  const EmbreeScene scene(mesh);
  tbb::enumerable_thread_specific<unsigned long long> hits(0ull);
  tbb::parallel_for(std::size_t{0}, sphere.size(), [&](std::size_t v) {
    set_flush_denormals();
    const Camera camera = make_viewpoint_camera(sphere.positions[v], width, height);
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    alignas(64) RTCRayHit16 packet;
    alignas(64) int valid[16];
    unsigned long long& local = hits.local();
    for (int row = 0; row < height; row += 4) {
      for (int col = 0; col < width; col += 4) {
        for (int lane = 0; lane < 16; ++lane) {
          const int r = row + lane / 4, c = col + lane % 4;
          valid[lane] = (r < height && c < width) ? -1 : 0;
          const Vec3 d = pixel_direction(camera, c, r);
          packet.ray.org_x[lane] = static_cast<float>(camera.eye.x);
          packet.ray.org_y[lane] = static_cast<float>(camera.eye.y);
          packet.ray.org_z[lane] = static_cast<float>(camera.eye.z);
          packet.ray.dir_x[lane] = static_cast<float>(d.x);
          packet.ray.dir_y[lane] = static_cast<float>(d.y);
          packet.ray.dir_z[lane] = static_cast<float>(d.z);
          packet.ray.tnear[lane] = 0;
          packet.ray.tfar[lane] = 1e30f;
          packet.ray.time[lane] = 0;
          packet.ray.mask[lane] = ~0u;
          packet.ray.id[lane] = 0;
          packet.ray.flags[lane] = 0;
          packet.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect16(valid, scene.scene(), &context, &packet);
        for (int lane = 0; lane < 16; ++lane)
          local += packet.hit.geomID[lane] != RTC_INVALID_GEOMETRY_ID;
      }
    }
  });
  const double seconds = bench::now_seconds() - start;
  unsigned long long total = 0;
  for (auto h : hits) total += h;
  if (total == 0) std::printf("  (bare loop saw nothing)\n");
  return seconds;
}

void run_case(const std::string& name, const Mesh& raw, std::size_t viewpoints, int width,
              int height) {
  const Mesh mesh = normalize_to_unit_sphere(raw);
  ChannelSettings settings;
  settings.viewpoints = viewpoints;
  settings.visibility.width = width;
  settings.visibility.height = height;
  // Interleaved repetitions, best of each: the ratio stays meaningful on a busy machine.
  constexpr int kRepetitions = 2;
  double channel_seconds = 1e30, bare = 1e30, peak = 0, memory_before = 0;
  std::optional<ChannelAnalysis> analysis;
  for (int rep = 0; rep < kRepetitions; ++rep) {
    analysis.reset();
    bench::reset_peak_memory();
    memory_before = bench::peak_memory_mib();
    const double start = bench::now_seconds();
    analysis = analyze_channel(mesh, settings);
    channel_seconds = std::min(channel_seconds, bench::now_seconds() - start);
    peak = std::max(peak, bench::peak_memory_mib());
    bare = std::min(bare, bare_embree_seconds(mesh, analysis->sphere, width, height));
  }
  const double measures_start = bench::now_seconds();
  const ChannelTotals totals = channel_totals(analysis->channel);
  const auto vmi = all_viewpoint_mutual_information(analysis->channel);
  const double measures_seconds = bench::now_seconds() - measures_start;
  const double rays = static_cast<double>(viewpoints) * width * height;
  std::printf("%s: %zu triangles, %zu viewpoints x %dx%d = %.0f Mrays\n", name.c_str(),
              mesh.triangles.size(), viewpoints, width, height, rays / 1e6);
  std::printf("  (best of %d interleaved runs)\n", kRepetitions);
  std::printf("  channel   %7.2f s  %6.1f Mrays/s  (nonzeros %zu, I(V,O) %.4f, H(O) %.4f)\n",
              channel_seconds, rays / channel_seconds / 1e6,
              analysis->channel.conditional.triangles.size(), totals.I_VO, totals.H_O);
  std::printf("  bare loop %7.2f s  %6.1f Mrays/s\n", bare, rays / bare / 1e6);
  std::printf("  ratio channel/bare %.3f\n", channel_seconds / bare);
  std::printf("  measures (totals + %zu VMI) %.3f s\n", vmi.size(), measures_seconds);
  std::printf("  peak memory %.0f MiB (process before: %.0f MiB)\n", peak, memory_before);
}

}  // namespace

int main() {
  // ~60k triangles: the Stanford bunny of ../shared if present, else a procedural torus.
  if (const auto bunny = bench::shared_data("classic/stanford-bunny.obj")) {
    run_case("stanford-bunny", load_mesh_file(*bunny).mesh, 642, 640, 480);
  } else {
    run_case("torus-60k", make_torus(1.0, 0.35, 250, 120), 642, 640, 480);
  }
  // ~1M triangles: igea subdivided once (1.07M), else a subdivided procedural torus.
  if (const auto igea = bench::shared_data("classic/igea.ply")) {
    run_case("igea x4", subdivide_midpoint(load_mesh_file(*igea).mesh), 642, 640, 480);
  } else {
    run_case("torus-1M", subdivide_midpoint(make_torus(1.0, 0.35, 500, 250)), 642, 640, 480);
  }
  return 0;
}
