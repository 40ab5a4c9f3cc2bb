// The clustered channel V -> O^ (thesis 3.2, data processing inequality (2.4)) on equal-area
// patches, and the unstability sphere made on it (3.10): partition properties, the channel's
// identities, the limiting clusterings, and the unstability's independence from the tessellation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "channel/clustered_channel.h"
#include "channel/information.h"
#include "channel/patch_unstability.h"
#include "channel/viewpoint_measures.h"
#include "channel_fixtures.h"
#include "common/error.h"
#include "mesh/adjacency.h"
#include "mesh/bounding_sphere.h"
#include "mesh/procedural.h"
#include "mesh/subdivide.h"
#include "mesh/triangle_patches.h"
#include "sphere/viewpoint_sphere.h"

namespace vp {
namespace {

using test::relative_l2;

Mesh torus() {
  return make_torus(1.0, 0.35, 48, 24);
}  // 2304 triangles

// Every triangle of `patch` reached from its first one through edge-adjacent triangles of it.
bool connected(const std::vector<std::uint32_t>& patch_of,
               const std::vector<std::vector<std::uint32_t>>& adjacency, std::uint32_t patch) {
  std::vector<std::uint32_t> members;
  for (std::uint32_t t = 0; t < patch_of.size(); ++t) {
    if (patch_of[t] == patch) members.push_back(t);
  }
  if (members.empty()) return false;
  std::vector<char> reached(patch_of.size(), 0);
  std::vector<std::uint32_t> stack{members.front()};
  reached[members.front()] = 1;
  std::size_t count = 0;
  while (!stack.empty()) {
    const std::uint32_t t = stack.back();
    stack.pop_back();
    ++count;
    for (const std::uint32_t u : adjacency[t]) {
      if (patch_of[u] == patch && !reached[u]) {
        reached[u] = 1;
        stack.push_back(u);
      }
    }
  }
  return count == members.size();
}

TEST(TrianglePatches, ConnectedPatchesOfAboutTheTargetArea) {
  const Mesh mesh = torus();
  const auto adjacency = edge_adjacent_triangles(mesh);
  const std::vector<double> areas = triangle_areas(mesh);
  const std::size_t target = 100;
  const auto patch_of = equal_area_patches(areas, adjacency, target);
  ASSERT_EQ(patch_of.size(), mesh.triangles.size());
  const std::size_t count = patch_count(patch_of);
  EXPECT_GE(count, target);
  EXPECT_LE(count, target + target / 2);
  const double total = std::accumulate(areas.begin(), areas.end(), 0.0);
  const double largest = *std::max_element(areas.begin(), areas.end());
  std::vector<double> patch_area(count, 0.0);
  for (std::size_t t = 0; t < areas.size(); ++t) patch_area[patch_of[t]] += areas[t];
  std::size_t full = 0;
  for (std::uint32_t p = 0; p < count; ++p) {
    EXPECT_TRUE(connected(patch_of, adjacency, p)) << "patch " << p;
    EXPECT_GT(patch_area[p], 0.0);
    // A patch stops growing at the target: it exceeds it by less than one triangle.
    EXPECT_LT(patch_area[p], total / target + largest) << "patch " << p;
    if (patch_area[p] >= total / target) ++full;
  }
  EXPECT_GE(full, target * 8 / 10);  // leftover fragments are the exception
}

TEST(TrianglePatches, OnePatchPerComponentAtMostAndSameForAScaledMesh) {
  // Two separate objects: no patch spans both, and a target of 1 gives one patch per component.
  Mesh two = make_cube();
  Mesh other = make_cube(0.5);
  translate_mesh(other, {3, 0, 0});
  append_mesh(two, other);
  const auto adjacency = edge_adjacent_triangles(two);
  const auto whole = equal_area_patches(triangle_areas(two), adjacency, 1);
  EXPECT_EQ(patch_count(whole), 2u);
  for (std::size_t t = 0; t < two.triangles.size(); ++t) {
    EXPECT_EQ(whole[t], t < 12 ? 0u : 1u) << t;
  }
  // The partition sees area shares only: scaling by 2 (exact in floating point) changes nothing.
  const Mesh mesh = torus();
  Mesh scaled = mesh;
  for (auto& v : scaled.vertices) v = v * 2.0;
  const auto a = equal_area_patches(triangle_areas(mesh), edge_adjacent_triangles(mesh), 50);
  const auto b = equal_area_patches(triangle_areas(scaled), edge_adjacent_triangles(scaled), 50);
  EXPECT_EQ(a, b);
}

TEST(TrianglePatches, RejectsMismatchedInput) {
  const Mesh mesh = make_cube();
  const auto adjacency = edge_adjacent_triangles(mesh);
  std::vector<double> areas = triangle_areas(mesh);
  EXPECT_THROW(equal_area_patches(areas, adjacency, 0), Error);
  areas.pop_back();
  EXPECT_THROW(equal_area_patches(areas, adjacency, 10), Error);
}

class ClusteredChannel : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    mesh_ = new Mesh(normalize_to_unit_sphere(torus()));
    analysis_ = new ChannelAnalysis(analyze_channel(*mesh_, test::small_settings()));
  }
  static void TearDownTestSuite() {
    delete analysis_;
    delete mesh_;
  }
  static const ViewpointChannel& channel() { return analysis_->channel; }
  static std::vector<std::uint32_t> patches(std::size_t target) {
    return equal_area_patches(triangle_areas(*mesh_), edge_adjacent_triangles(*mesh_), target);
  }
  static Mesh* mesh_;
  static ChannelAnalysis* analysis_;
};
Mesh* ClusteredChannel::mesh_ = nullptr;
ChannelAnalysis* ClusteredChannel::analysis_ = nullptr;

TEST_F(ClusteredChannel, EveryPolygonItsOwnClusterIsTheChannel) {
  std::vector<std::uint32_t> identity(channel().triangle_count());
  std::iota(identity.begin(), identity.end(), 0u);
  const ViewpointChannel same = cluster_polygons(channel(), identity);
  ASSERT_EQ(same.triangle_count(), channel().triangle_count());
  for (std::size_t o = 0; o < same.triangle_count(); ++o) {
    EXPECT_NEAR(same.p_o[o], channel().p_o[o], 1e-12);
  }
  for (std::size_t v = 0; v < same.viewpoint_count(); v += 17) {
    EXPECT_NEAR(viewpoint_mutual_information(same, v), viewpoint_mutual_information(channel(), v),
                1e-12);
    for (const auto j : analysis_->sphere.neighbours[v]) {
      EXPECT_NEAR(viewpoint_dissimilarity(same, v, j), viewpoint_dissimilarity(channel(), v, j),
                  1e-12);
    }
  }
}

TEST_F(ClusteredChannel, IdentitiesAndTheDataProcessingInequality) {
  const ViewpointChannel clustered = cluster_polygons(channel(), patches(60));
  EXPECT_EQ(clustered.p_v, channel().p_v);
  // Rows are distributions and p(O^) their mixture (3.1).
  for (std::size_t v = 0; v < clustered.viewpoint_count(); ++v) {
    if (channel().p_v[v] == 0) continue;
    const auto row = clustered.conditional.row_areas(v);
    EXPECT_NEAR(std::accumulate(row.begin(), row.end(), 0.0), 1.0, 1e-5) << v;
  }
  EXPECT_NEAR(std::accumulate(clustered.p_o.begin(), clustered.p_o.end(), 0.0), 1.0, 1e-9);
  const ChannelTotals fine = channel_totals(channel());
  const ChannelTotals coarse = channel_totals(clustered);
  EXPECT_NEAR(coarse.H_O, coarse.H_O_given_V + coarse.I_VO, 1e-9);  // H(O^) = H(O^|V) + I(V,O^)
  EXPECT_LE(coarse.I_VO, fine.I_VO + 1e-9);                         // (2.4)
  EXPECT_GT(coarse.I_VO, 0.5 * fine.I_VO);  // 60 patches keep most of what the views tell apart
  // D (3.8) is the information lost by merging two views: it cannot grow under clustering, and
  // its Jensen-Shannon form (3.9) agrees.
  for (std::size_t v = 0; v < clustered.viewpoint_count(); v += 7) {
    for (const auto j : analysis_->sphere.neighbours[v]) {
      const double d = viewpoint_dissimilarity(clustered, v, j);
      EXPECT_LE(d, viewpoint_dissimilarity(channel(), v, j) + 1e-9);
      EXPECT_NEAR(d, viewpoint_dissimilarity_js(clustered, v, j), 1e-9);
    }
  }
}

TEST_F(ClusteredChannel, OneClusterTellsNothing) {
  const std::vector<std::uint32_t> one(channel().triangle_count(), 0);
  const ViewpointChannel all = cluster_polygons(channel(), one);
  EXPECT_EQ(all.triangle_count(), 1u);
  EXPECT_NEAR(channel_totals(all).I_VO, 0.0, 1e-7);
  for (const double u : unstability_sphere(all, analysis_->sphere)) EXPECT_NEAR(u, 0.0, 1e-7);
}

TEST_F(ClusteredChannel, RejectsAClusteringOfAnotherMesh) {
  EXPECT_THROW(cluster_polygons(channel(), std::vector<std::uint32_t>(5, 0)), Error);
}

TEST(SpacingNormalizedUnstability, IsTheThesisUnstabilityWhereNeighbourAnglesAreEqual) {
  // The icosahedron's neighbours are all arccos(1/sqrt 5) apart.
  const double theta = std::acos(1 / std::sqrt(5.0));
  const auto twelve = test::channel_of(torus(), test::small_settings(12));
  EXPECT_NEAR(mean_squared_neighbour_angle(twelve.sphere), theta * theta, 1e-12);
  const double mean = mean_squared_neighbour_angle(twelve.sphere);
  for (std::size_t v = 0; v < 12; ++v) {
    EXPECT_NEAR(spacing_normalized_unstability(twelve.channel, twelve.sphere, v, mean),
                viewpoint_unstability(twelve.channel, twelve.sphere, v), 1e-12);
  }
  // On finer spheres the angles differ, and their mean square lies between the extremes.
  const ViewpointSphere sphere = make_viewpoint_sphere(3);
  double lo = 10, hi = 0;
  for (std::size_t v = 0; v < sphere.size(); ++v) {
    for (const auto j : sphere.neighbours[v]) {
      const double c = dot(sphere.positions[v], sphere.positions[j]) / (3.0 * 3.0);
      const double t = std::acos(std::clamp(c, -1.0, 1.0));
      lo = std::min(lo, t * t);
      hi = std::max(hi, t * t);
    }
  }
  EXPECT_GT(hi / lo, 1.2);
  const double m = mean_squared_neighbour_angle(sphere);
  EXPECT_GT(m, lo);
  EXPECT_LT(m, hi);
}

std::vector<double> thesis_unstability(const ChannelAnalysis& a) {
  std::vector<double> u;
  for (std::size_t v = 0; v < a.sphere.size(); ++v) {
    u.push_back(viewpoint_unstability(a.channel, a.sphere, v));
  }
  return u;
}

// Splitting every triangle into four moves the unstability sphere of patches little, and much less
// than the thesis's unstability on the triangles, which grows with the estimator's noise.
TEST(PatchUnstability, AlmostUnchangedUnderSubdivision) {
  const auto settings = test::small_settings(162, 320, 240);
  const Mesh coarse = normalize_to_unit_sphere(make_torus(1.0, 0.35, 32, 16));
  const Mesh fine = normalize_to_unit_sphere(subdivide_midpoint(subdivide_midpoint(coarse)));
  const ChannelAnalysis a = analyze_channel(coarse, settings);
  const ChannelAnalysis b = analyze_channel(fine, settings);
  const auto u_coarse =
      patch_unstability(a, triangle_areas(coarse), edge_adjacent_triangles(coarse));
  const auto u_fine = patch_unstability(b, triangle_areas(fine), edge_adjacent_triangles(fine));
  const double patches = relative_l2(u_coarse, u_fine);
  const double triangles = relative_l2(thesis_unstability(a), thesis_unstability(b));
  EXPECT_LT(patches, 0.1);  // 0.06 measured, against 0.30 on the triangles
  EXPECT_LT(patches, 0.35 * triangles);
}

}  // namespace
}  // namespace vp
