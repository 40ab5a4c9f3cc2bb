#include <algorithm>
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

// Occlusion rays from the eye to sample points, sixteen to a packet whatever triangle they belong
// to (with few samples per triangle a packet per triangle would run mostly empty lanes).
class OcclusionBatch {
 public:
  OcclusionBatch(RTCScene scene, const Vec3& eye) : scene_(scene) {
    rtcInitIntersectContext(&context_);
    context_.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    for (int lane = 0; lane < 16; ++lane) {
      packet_.org_x[lane] = static_cast<float>(eye.x);
      packet_.org_y[lane] = static_cast<float>(eye.y);
      packet_.org_z[lane] = static_cast<float>(eye.z);
    }
    eye_ = eye;
  }

  /// Queues a ray to point p on triangle t; full packets are cast at once.
  template <typename OnVisible>
  void add(std::uint32_t t, const Vec3& p, OnVisible&& on_visible) {
    const Vec3 d = p - eye_;
    packet_.dir_x[size_] = static_cast<float>(d.x);
    packet_.dir_y[size_] = static_cast<float>(d.y);
    packet_.dir_z[size_] = static_cast<float>(d.z);
    owner_[size_] = t;
    if (++size_ == 16) flush(on_visible);
  }

  template <typename OnVisible>
  void flush(OnVisible&& on_visible) {
    if (size_ == 0) return;
    alignas(64) int valid[16];
    for (int lane = 0; lane < 16; ++lane) {
      valid[lane] = lane < size_ ? -1 : 0;
      packet_.tnear[lane] = 0.0f;
      // Stop just short of the sample so the triangle itself does not occlude it.
      packet_.tfar[lane] = 1.0f - 1e-4f;
      packet_.time[lane] = 0.0f;
      packet_.mask[lane] = 0xFFFFFFFFu;
      packet_.id[lane] = static_cast<unsigned>(lane);
      packet_.flags[lane] = 0;
    }
    rtcOccluded16(valid, scene_, &context_, &packet_);
    for (int lane = 0; lane < size_; ++lane) {
      if (packet_.tfar[lane] >= 0.0f) on_visible(owner_[lane]);  // occluded rays get tfar = -inf
    }
    size_ = 0;
  }

 private:
  RTCScene scene_;
  RTCIntersectContext context_;
  alignas(64) RTCRay16 packet_;
  std::uint32_t owner_[16] = {};
  int size_ = 0;
  Vec3 eye_;
};

}  // namespace

std::vector<std::uint32_t> spatial_order(const Mesh& mesh) {
  // Morton (Z-order) code of each centroid on a 2^10 grid over the unit cube [-1,1]^3.
  const auto spread = [](std::uint32_t x) {
    std::uint64_t v = x & 0x3FF;
    v = (v | (v << 16)) & 0x030000FF;
    v = (v | (v << 8)) & 0x0300F00F;
    v = (v | (v << 4)) & 0x030C30C3;
    v = (v | (v << 2)) & 0x09249249;
    return v;
  };
  const auto cell = [](double x) {
    return static_cast<std::uint32_t>(std::clamp((x + 1.0) * 512.0, 0.0, 1023.0));
  };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(mesh.triangles.size());
  for (std::uint32_t t = 0; t < keyed.size(); ++t) {
    const Vec3 c = triangle_centroid(mesh, t);
    keyed[t] = {spread(cell(c.x)) | (spread(cell(c.y)) << 1) | (spread(cell(c.z)) << 2), t};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::uint32_t> order(keyed.size());
  for (std::size_t i = 0; i < keyed.size(); ++i) order[i] = keyed[i].second;
  return order;
}

void accumulate_object_row(RTCScene scene, const Mesh& mesh, std::span<const std::uint32_t> order,
                           const Vec3& eye, int grid, RowAccumulator& row) {
  thread_local int cached_grid = -1;
  thread_local std::vector<std::array<double, 2>> samples;
  if (cached_grid != grid) {
    samples = stratified_barycentrics(grid);
    cached_grid = grid;
  }
  // Each visible sample adds omega(t) / #samples to its triangle: omega times the visible fraction.
  thread_local std::vector<float> share;
  share.resize(mesh.triangles.size());
  const double per_sample = 1.0 / static_cast<double>(samples.size());
  const auto on_visible = [&](std::uint32_t t) { row.add(t, share[t]); };
  OcclusionBatch batch(scene, eye);
  for (const std::uint32_t t : order) {
    const auto& tri = mesh.triangles[t];
    const Vec3 a = mesh.vertices[tri[0]], b = mesh.vertices[tri[1]], c = mesh.vertices[tri[2]];
    const double omega = triangle_solid_angle(a - eye, b - eye, c - eye);
    share[t] = static_cast<float>(omega * per_sample);
    if (!(omega > 0)) continue;
    for (const auto& uv : samples) batch.add(t, a + (b - a) * uv[0] + (c - a) * uv[1], on_visible);
  }
  batch.flush(on_visible);
}

}  // namespace vp
