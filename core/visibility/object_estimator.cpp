#include <cmath>

#include "visibility/estimators.h"
#include "visibility/visibility.h"

namespace vp {

namespace {

// Barycentric centroids of the grid^2 sub-triangles of a regular subdivision: stratified samples.
std::vector<std::array<double, 2>> stratified_barycentrics(int grid) {
  std::vector<std::array<double, 2>> samples;
  const double n = grid;
  for (int i = 0; i < grid; ++i) {
    for (int j = 0; i + j < grid; ++j) {
      samples.push_back({(i + 1.0 / 3.0) / n, (j + 1.0 / 3.0) / n});  // upward sub-triangle
      if (i + j + 1 < grid) samples.push_back({(i + 2.0 / 3.0) / n, (j + 2.0 / 3.0) / n});
    }
  }
  return samples;
}

}  // namespace

void accumulate_object_row(RTCScene scene, const Mesh& mesh, const Vec3& eye, int grid,
                           RowAccumulator& row) {
  thread_local int cached_grid = -1;
  thread_local std::vector<std::array<double, 2>> samples;
  if (cached_grid != grid) {
    samples = stratified_barycentrics(grid);
    cached_grid = grid;
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(64) RTCRay16 packet;
  alignas(64) int valid[16];
  const std::size_t count = samples.size();
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3 a = mesh.vertices[tri[0]], b = mesh.vertices[tri[1]], c = mesh.vertices[tri[2]];
    const double omega = triangle_solid_angle(a - eye, b - eye, c - eye);
    if (!(omega > 0)) continue;
    std::size_t visible = 0;
    for (std::size_t first = 0; first < count; first += 16) {
      for (int lane = 0; lane < 16; ++lane) {
        const std::size_t s = first + lane;
        valid[lane] = s < count ? -1 : 0;
        const auto& uv = samples[s < count ? s : 0];
        const Vec3 p = a + (b - a) * uv[0] + (c - a) * uv[1];
        const Vec3 d = p - eye;
        packet.org_x[lane] = static_cast<float>(eye.x);
        packet.org_y[lane] = static_cast<float>(eye.y);
        packet.org_z[lane] = static_cast<float>(eye.z);
        packet.dir_x[lane] = static_cast<float>(d.x);
        packet.dir_y[lane] = static_cast<float>(d.y);
        packet.dir_z[lane] = static_cast<float>(d.z);
        packet.tnear[lane] = 0.0f;
        // Stop just short of the sample so the triangle itself does not occlude it.
        packet.tfar[lane] = 1.0f - 1e-4f;
        packet.time[lane] = 0.0f;
        packet.mask[lane] = 0xFFFFFFFFu;
        packet.id[lane] = static_cast<unsigned>(lane);
        packet.flags[lane] = 0;
      }
      rtcOccluded16(valid, scene, &context, &packet);
      for (int lane = 0; lane < 16; ++lane) {
        // Embree sets tfar to -inf for occluded rays.
        if (valid[lane] && packet.tfar[lane] >= 0.0f) ++visible;
      }
    }
    if (visible > 0) row.add(t, omega * static_cast<double>(visible) / static_cast<double>(count));
  }
}

}  // namespace vp
