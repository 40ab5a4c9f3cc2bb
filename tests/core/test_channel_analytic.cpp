// Closed-form cases: a cube seen face-on and corner-on, a sphere, and mirror symmetry.
#include <gtest/gtest.h>

#include <cmath>

#include "channel/viewpoint_measures.h"
#include "channel_fixtures.h"
#include "mesh/procedural.h"

namespace vp {
namespace {

// Rotates the mesh so that direction `from` (unit) points along `to` (unit) (Rodrigues).
Mesh rotated(const Mesh& mesh, const Vec3& from, const Vec3& to) {
  const Vec3 axis = cross(from, to);
  const double s = norm(axis), c = dot(from, to);
  Mesh out = mesh;
  if (s < 1e-12) return out;
  const Vec3 k = axis / s;
  for (auto& p : out.vertices) p = p * c + cross(k, p) * s + k * (dot(k, p) * (1 - c));
  return out;
}

TEST(CubeVmi, FaceOnIsLog6CornerIsOneBit) {
  // A cube's 12 triangles are equally likely on average (p(O) ~ 1/12). Seen face-on only one face
  // (2 triangles) is visible: VMI = log2(6). From a corner three faces are seen equally: VMI = 1
  // bit.
  auto settings = test::small_settings(642, 320, 240);
  const auto sphere = make_viewpoint_sphere(3);
  const Vec3 target = normalized(sphere.positions[0]);
  const auto face_on = test::channel_of(rotated(make_cube(), {0, 0, 1}, target), settings);
  const auto corner =
      test::channel_of(rotated(make_cube(), normalized({1, 1, 1}), target), settings);
  for (const auto* a : {&face_on, &corner}) {
    for (const double p : a->channel.p_o) EXPECT_NEAR(p, 1.0 / 12, 0.01);
  }
  EXPECT_NEAR(viewpoint_mutual_information(face_on.channel, 0), std::log2(6.0), 0.05);
  EXPECT_NEAR(viewpoint_mutual_information(corner.channel, 0), 1.0, 0.1);
  EXPECT_EQ(face_on.channel.visible_count[0], 2u);
  EXPECT_EQ(corner.channel.visible_count[0], 6u);
  // Unstability (3.10): from radius 3 a step to a neighbour still shows only the front face, so the
  // face-on view is stable, while at a corner the three faces' shares shift with every step.
  EXPECT_LT(viewpoint_unstability(face_on.channel, face_on.sphere, 0),
            0.1 * viewpoint_unstability(corner.channel, corner.sphere, 0));
}

TEST(SphereVmi, ConstantOverViewpoints) {
  // Every viewpoint sees a sphere alike: the VMI sphere is flat and each VMI equals I(V,O). (Not
  // zero: from radius 3 a viewpoint sees a third of the surface.)
  const auto a = test::channel_of(make_icosphere(4));
  const auto vmi = all_viewpoint_mutual_information(a.channel);
  const double i_vo = channel_totals(a.channel).I_VO;
  for (const double x : vmi) EXPECT_NEAR(x, i_vo, 0.02 * i_vo);
  EXPECT_GT(i_vo, std::log2(3.0) - 0.1);
}

TEST(SymmetricModel, MirrorViewpointsHaveEqualMeasures) {
  // A box symmetric under x -> -x, on a viewpoint sphere symmetric under the same mirror.
  const auto a = test::channel_of(make_box(1, 0.6, 0.35, 3), test::small_settings(162, 320, 240));
  const auto vmi = all_viewpoint_mutual_information(a.channel);
  for (std::size_t v = 0; v < vmi.size(); ++v) {
    const auto& p = a.sphere.positions[v];
    const auto m = nearest_viewpoint(a.sphere, {-p.x, p.y, p.z});
    EXPECT_NEAR(vmi[v], vmi[m], 0.01 * (vmi[v] + 0.01)) << v << " vs " << m;
    EXPECT_NEAR(viewpoint_entropy(a.channel, v), viewpoint_entropy(a.channel, m), 0.01);
  }
}

TEST(Measures, HeuristicAndKullbackLeiblerSenses) {
  const Mesh box = make_box(1, 0.6, 0.35, 2);
  const auto a = test::channel_of(box);
  const auto areas = triangle_areas(normalize_to_unit_sphere(box));
  for (std::size_t v = 0; v < a.channel.viewpoint_count(); ++v) {
    const double hm = heuristic_measure(a.channel, v, a.view_solid_angle);
    // Visible fraction <= 1 plus covered fraction of the image < 1.
    EXPECT_GT(hm, 0);
    EXPECT_LT(hm, 2);
    EXPECT_GE(viewpoint_kullback_leibler(a.channel, v, areas), -1e-9);
    EXPECT_LE(viewpoint_entropy(a.channel, v),
              std::log2(static_cast<double>(a.channel.visible_count[v])) + 1e-9);
  }
}

}  // namespace
}  // namespace vp
