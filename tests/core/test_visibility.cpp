#include <gtest/gtest.h>
#include <tbb/parallel_for.h>
#include <xmmintrin.h>

#include <atomic>
#include <cmath>
#include <numbers>

#include "mesh/bounding_sphere.h"
#include "mesh/procedural.h"
#include "visibility/camera.h"
#include "visibility/tile_packet.h"
#include "visibility/visibility.h"

namespace vp {
namespace {

double row_total(const ProjectedAreas& a, std::size_t v) {
  double total = 0;
  for (const float x : a.row_areas(v)) total += x;
  return total;
}

TEST(Camera, EnclosesTheUnitSphereAndIsOrthonormal) {
  const Camera c = make_viewpoint_camera({0, 0, 3}, 640, 480);
  EXPECT_NEAR(dot(c.forward, Vec3{0, 0, -1}), 1.0, 1e-12);
  EXPECT_NEAR(dot(c.right, c.up), 0.0, 1e-12);
  EXPECT_NEAR(dot(c.right, c.forward), 0.0, 1e-12);
  // The top-centre ray is tangent to the unit sphere: its angle to the axis is asin(1/3).
  const Vec3 top = normalized(c.forward + c.up * (0.5 * c.height * c.pixel_size));
  EXPECT_NEAR(std::acos(dot(top, c.forward)), std::asin(1.0 / 3.0), 1e-12);
}

TEST(Camera, ImageUpFollowsTheWorldUpAndFallsBackWhenLookingAlongIt) {
  // The default is +Z, as the channel has always used.
  const Camera z = make_viewpoint_camera({3, 0, 0}, 64, 48);
  EXPECT_NEAR(dot(z.up, Vec3{0, 0, 1}), 1.0, 1e-12);
  for (const Vec3 up : {Vec3{0, 1, 0}, Vec3{0, -1, 0}, Vec3{1, 0, 0}, Vec3{0, 0, -1}}) {
    // From the side, image up is the world up projected: exactly the axis here.
    const Vec3 side = std::abs(up.x) > 0 ? Vec3{0, 0, 3} : Vec3{3, 0, 0};
    const Camera c = make_viewpoint_camera(side, 64, 48, 1.0, up);
    EXPECT_NEAR(dot(c.up, up), 1.0, 1e-12);
    EXPECT_NEAR(dot(c.right, c.up), 0.0, 1e-12);
    EXPECT_NEAR(dot(cross(c.right, c.up), -c.forward), 1.0, 1e-12) << "right-handed";
    // Looking straight down the axis, image up is the fallback, still orthonormal.
    const Camera above = make_viewpoint_camera(up * 3.0, 64, 48, 1.0, up);
    const Vec3 fallback = up_fallback(up);
    EXPECT_NEAR(dot(fallback, up), 0.0, 1e-12);
    EXPECT_NEAR(dot(above.up, fallback), 1.0, 1e-12);
    EXPECT_NEAR(dot(above.right, above.forward), 0.0, 1e-12);
  }
  // +Z keeps the camera's old rule: +Y when looking along Z.
  EXPECT_NEAR(dot(make_viewpoint_camera({0, 0, 3}, 64, 48).up, Vec3{0, 1, 0}), 1.0, 1e-12);
  // A slanted up is projected, and a tilt of the eye does not change the image's up direction.
  const Camera slanted = make_viewpoint_camera({0, 3, 0.5}, 64, 48, 1.0, {0, 1, 0});
  EXPECT_GT(dot(slanted.up, Vec3{0, 1, 0}), 0.1);
}

TEST(Camera, PixelSolidAnglesSumToTheImage) {
  const Camera c = make_viewpoint_camera({1, 2, 2}, 64, 48);
  const auto omega = pixel_solid_angles(c);
  double total = 0;
  for (const float w : omega) total += w;
  EXPECT_NEAR(total, image_solid_angle(c), 1e-6);
  // The corner pixel is seen at a slant: smaller than the centre one.
  EXPECT_LT(omega.front(), omega[24 * 64 + 32]);
}

TEST(TilePacket, CastsEachPixelsOwnRayAndMasksPixelsOutsideTheImage) {
  // 37x23 is not a multiple of the tile, so that edge tiles have lanes outside the image.
  for (const auto& [w, h] : {std::pair{37, 23}, std::pair{16, 12}}) {
    const Camera c = make_viewpoint_camera({0.5, -2, 2.2}, w, h);
    alignas(64) RTCRayHit16 packet;
    alignas(64) int valid[16];
    const TileRays rays(c);
    int inside = 0;
    for (int row = 0; row < c.height; row += kTileSide) {
      for (int column = 0; column < c.width; column += kTileSide) {
        rays.fill(column, row, packet, valid);
        for (int lane = 0; lane < 16; ++lane) {
          const int r = row + lane / kTileSide, col = column + lane % kTileSide;
          const bool in = r < c.height && col < c.width;
          ASSERT_EQ(valid[lane], in ? -1 : 0);
          inside += in;
          const Vec3 d = pixel_direction(c, in ? col : 0, in ? r : 0);
          EXPECT_EQ(packet.ray.dir_x[lane], static_cast<float>(d.x));
          EXPECT_EQ(packet.ray.dir_y[lane], static_cast<float>(d.y));
          EXPECT_EQ(packet.ray.dir_z[lane], static_cast<float>(d.z));
          EXPECT_EQ(packet.ray.org_x[lane], static_cast<float>(c.eye.x));
          EXPECT_EQ(packet.hit.geomID[lane], RTC_INVALID_GEOMETRY_ID);
          EXPECT_EQ(packet.ray.tnear[lane], 0.0f);
          EXPECT_TRUE(std::isinf(packet.ray.tfar[lane]));
        }
      }
    }
    EXPECT_EQ(inside, c.width * c.height);
  }
}

TEST(SolidAngle, OctantIsAnEighthOfTheSphere) {
  EXPECT_NEAR(triangle_solid_angle({1, 0, 0}, {0, 1, 0}, {0, 0, 1}), 4 * std::numbers::pi / 8,
              1e-12);
  EXPECT_NEAR(triangle_solid_angle({1, 0, 0}, {0, 0, 1}, {0, 1, 0}), 4 * std::numbers::pi / 8,
              1e-12);
}

// From radius 3 the unit sphere subtends a cap of solid angle 2 pi (1 - cos a), sin a = 1/3.
TEST(Visibility, BothEstimatorsSeeTheSphereCap) {
  const Mesh sphere_mesh = make_icosphere(4);  // inscribed in the unit sphere: a hair smaller
  const auto sphere = make_viewpoint_sphere(1);
  const double cap = 2 * std::numbers::pi * (1 - std::sqrt(8.0) / 3.0);
  VisibilitySettings image;
  image.width = 320;
  image.height = 240;
  VisibilitySettings object;
  object.estimator = Estimator::object;
  object.object_samples = 9;
  const auto by_image = compute_projected_areas(sphere_mesh, sphere, image);
  const auto by_object = compute_projected_areas(sphere_mesh, sphere, object);
  ASSERT_EQ(by_image.viewpoint_count(), sphere.size());
  for (std::size_t v = 0; v < sphere.size(); ++v) {
    EXPECT_NEAR(row_total(by_image, v), cap, 0.02 * cap) << v;
    EXPECT_NEAR(row_total(by_object, v), cap, 0.02 * cap) << v;
    // Rows are sorted and hold only seen triangles: about a third of a sphere seen from radius 3.
    const auto tris = by_image.row_triangles(v);
    EXPECT_TRUE(std::is_sorted(tris.begin(), tris.end()));
    EXPECT_NEAR(static_cast<double>(tris.size()) / sphere_mesh.triangles.size(), 1.0 / 3.0, 0.05);
  }
}

TEST(Visibility, EstimatorsAgreeOnAConvexBox) {
  const Mesh box = normalize_to_unit_sphere(make_box(1, 0.6, 0.3, 2));
  const auto sphere = make_viewpoint_sphere(1);
  VisibilitySettings image;
  image.width = 400;
  image.height = 300;
  VisibilitySettings object;
  object.estimator = Estimator::object;
  const auto a = compute_projected_areas(box, sphere, image);
  const auto b = compute_projected_areas(box, sphere, object);
  for (std::size_t v = 0; v < sphere.size(); ++v) {
    EXPECT_NEAR(row_total(a, v), row_total(b, v), 0.01 * row_total(b, v));
  }
}

TEST(Visibility, HiddenTrianglesAreNotSeen) {
  // A small box inside a large one is never visible from outside.
  Mesh m = make_box(0.5, 0.5, 0.5, 1);
  const std::size_t outer = m.triangles.size();
  append_mesh(m, make_box(0.1, 0.1, 0.1, 1));
  const auto sphere = make_viewpoint_sphere(1, 3.0 / 0.87);
  for (const Estimator e : {Estimator::image, Estimator::object}) {
    VisibilitySettings s;
    s.estimator = e;
    s.width = 160;
    s.height = 120;
    const auto a = compute_projected_areas(m, sphere, s);
    for (std::size_t v = 0; v < sphere.size(); ++v) {
      for (const auto t : a.row_triangles(v)) EXPECT_LT(t, outer);
    }
  }
}

TEST(Visibility, ProgressReachesTotal) {
  const auto sphere = make_viewpoint_sphere(0);
  std::atomic<std::size_t> calls{0}, last{0};
  VisibilitySettings s;
  s.width = 32;
  s.height = 24;
  compute_projected_areas(make_icosphere(1), sphere, s, [&](std::size_t done, std::size_t total) {
    EXPECT_EQ(total, 12u);
    ++calls;
    std::size_t prev = last.load();
    while (done > prev && !last.compare_exchange_weak(prev, done)) {
    }
  });
  EXPECT_EQ(calls.load(), 12u);
  EXPECT_EQ(last.load(), 12u);
}

// The loop flushes denormals for Embree's speed on TBB's shared workers (and the calling thread,
// which works too); afterwards every thread must be back in IEEE mode, or a later query or
// registration on those threads would flush its subnormal intermediates to zero.
TEST(Visibility, LeavesEveryThreadsFloatingPointModeAsItFound) {
  constexpr unsigned flush_bits = 0x8040u;  // MXCSR flush-to-zero and denormals-are-zero
  ASSERT_EQ(_mm_getcsr() & flush_bits, 0u);
  const auto sphere = make_viewpoint_sphere(1);
  for (const Estimator e : {Estimator::image, Estimator::object}) {
    VisibilitySettings s;
    s.estimator = e;
    s.width = 64;
    s.height = 48;
    compute_projected_areas(make_icosphere(2), sphere, s);
  }
  EXPECT_EQ(_mm_getcsr() & flush_bits, 0u);
  std::atomic<unsigned> seen{0};
  tbb::parallel_for(0, 4096, [&](int) { seen |= _mm_getcsr() & flush_bits; });
  EXPECT_EQ(seen.load(), 0u);
  volatile float tiny = 1e-39f;  // a float subnormal survives arithmetic in IEEE mode
  EXPECT_GT(tiny * 1.0f, 0.0f);
}

}  // namespace
}  // namespace vp
