// The thesis's central claim (3.2): splitting every triangle into four leaves the VMI sphere almost
// unchanged, while VE rises by about log2(4) = 2 bits and HM changes.
#include <gtest/gtest.h>

#include <cmath>

#include "channel/viewpoint_measures.h"
#include "channel_fixtures.h"
#include "mesh/load_mesh.h"
#include "mesh/procedural.h"
#include "mesh/subdivide.h"
#include "support/test_paths.h"

namespace vp {
namespace {

using test::relative_l2;

struct Spheres {
  std::vector<double> vmi, ve, hm;
};

Spheres measure(const Mesh& mesh, const ChannelSettings& s) {
  const auto a = test::channel_of(mesh, s);
  Spheres out;
  out.vmi = all_viewpoint_mutual_information(a.channel);
  for (std::size_t v = 0; v < a.channel.viewpoint_count(); ++v) {
    out.ve.push_back(viewpoint_entropy(a.channel, v));
    out.hm.push_back(heuristic_measure(a.channel, v, a.view_solid_angle));
  }
  return out;
}

double mean_difference(const std::vector<double>& fine, const std::vector<double>& coarse) {
  double d = 0;
  for (std::size_t i = 0; i < fine.size(); ++i) d += fine[i] - coarse[i];
  return d / static_cast<double>(fine.size());
}

void expect_thesis_claim(const Mesh& mesh, const ChannelSettings& s, double vmi_tolerance) {
  const Spheres coarse = measure(mesh, s);
  const Spheres fine = measure(subdivide_midpoint(mesh), s);
  EXPECT_LT(relative_l2(coarse.vmi, fine.vmi), vmi_tolerance);
  EXPECT_NEAR(mean_difference(fine.ve, coarse.ve), 2.0, 0.15);
}

// Splits into four only the triangles whose centroid has x > 0: an uneven discretisation. Midpoints
// lie on the unsplit neighbours' edges, so the surface has no gaps.
Mesh subdivide_positive_half(const Mesh& mesh) {
  Mesh out;
  out.vertices = mesh.vertices;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto tri = mesh.triangles[t];
    if (triangle_centroid(mesh, t).x <= 0) {
      out.triangles.push_back(tri);
      continue;
    }
    std::uint32_t mid[3];
    for (int k = 0; k < 3; ++k) {
      mid[k] = static_cast<std::uint32_t>(out.vertices.size());
      out.vertices.push_back((mesh.vertices[tri[k]] + mesh.vertices[tri[(k + 1) % 3]]) * 0.5);
    }
    out.triangles.push_back({tri[0], mid[0], mid[2]});
    out.triangles.push_back({mid[0], tri[1], mid[1]});
    out.triangles.push_back({mid[2], mid[1], tri[2]});
    out.triangles.push_back({mid[0], mid[1], mid[2]});
  }
  return out;
}

TEST(Subdivision, VmiInvariantOnABoxWithImages) {
  expect_thesis_claim(make_box(1, 0.6, 0.35, 3), test::small_settings(162, 320, 240), 0.02);
}

TEST(Subdivision, UnevenRefinementMovesHmAndVeButNotVmi) {
  // HM's first term counts polygons, so refining one side drags HM and VE towards the views of that
  // side (thesis fig. 3.5); VMI stays put.
  const auto s = test::small_settings(162, 320, 240);
  const Mesh box = make_box(1, 0.6, 0.35, 3);
  const Spheres coarse = measure(box, s);
  const Spheres uneven = measure(subdivide_positive_half(box), s);
  EXPECT_LT(relative_l2(coarse.vmi, uneven.vmi), 0.02);
  EXPECT_GT(relative_l2(coarse.hm, uneven.hm), 0.05);
  EXPECT_GT(relative_l2(coarse.ve, uneven.ve), 0.05);
}

TEST(Subdivision, VmiInvariantOnACupWithTheObjectEstimator) {
  auto s = test::small_settings();
  s.visibility.estimator = Estimator::object;
  s.visibility.object_samples = 4;
  expect_thesis_claim(make_cup(1, 1.4, 0.15, 24), s, 0.03);
}

TEST(Subdivision, VmiInvariantOnTheNpmTeapot) {
  VP_GENERATED_OR_SKIP(path, "teapot.obj");
  auto s = test::small_settings();
  s.visibility.estimator = Estimator::object;
  s.visibility.object_samples = 4;
  expect_thesis_claim(load_mesh_file(path).mesh, s, 0.05);
}

}  // namespace
}  // namespace vp
