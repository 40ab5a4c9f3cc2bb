// Properties of the polygon side of the channel (thesis ch. 5) on hand-made projected areas.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "channel/reversed_channel.h"
#include "channel/viewpoint_measures.h"
#include "common/error.h"
#include "mesh/adjacency.h"
#include "saliency/mesh_saliency.h"
#include "support/random_channel.h"
#include "support/small_channel.h"

namespace vp {
namespace {

ViewpointChannel random_channel(std::uint32_t seed,
                                InputDistribution input = InputDistribution::area) {
  return make_channel(test::random_projected_areas(20, 40, 0.4, seed), input);
}

/// A ring of triangles: o's neighbours are o-1 and o+1 (mod #F), plus o+7 for irregular degrees.
std::vector<std::vector<std::uint32_t>> ring_neighbours(std::size_t count) {
  std::vector<std::vector<std::uint32_t>> neighbours(count);
  const auto n = static_cast<std::uint32_t>(count);
  for (std::uint32_t o = 0; o < n; ++o) {
    neighbours[o] = {(o + n - 1) % n, (o + 1) % n};
    if (o % 3 == 0) {
      neighbours[o].push_back((o + 7) % n);
      neighbours[(o + 7) % n].push_back(o);
    }
  }
  return neighbours;
}

TEST(PolygonalDissimilarity, MergingFormEqualsJensenShannonForm) {
  for (const auto input : {InputDistribution::area, InputDistribution::uniform}) {
    const ViewpointChannel channel = random_channel(7, input);
    for (std::uint32_t i = 0; i < 40; i += 3) {
      for (std::uint32_t j = 1; j < 40; j += 5) {
        if (i == j) continue;
        const double merging = polygonal_dissimilarity(channel, i, j);
        const double js = polygonal_dissimilarity_js(channel, i, j);
        EXPECT_NEAR(merging, js, 1e-9) << i << " " << j;
        EXPECT_GE(js, -1e-12);
      }
    }
  }
}

TEST(PolygonalDissimilarity, IsSymmetricAndZeroForProportionalColumns) {
  // Triangles 0 and 1 are seen from the same viewpoints with proportional areas: p(V|o0) = p(V|o1).
  ProjectedAreas areas;
  areas.triangle_count = 3;
  areas.view_solid_angle = 1;
  const float rows[4][3] = {
      {0.2f, 0.1f, 0.3f}, {0.4f, 0.2f, 0.0f}, {0.0f, 0.0f, 0.5f}, {0.6f, 0.3f, 0.1f}};
  for (const auto& row : rows) {
    std::vector<std::uint32_t> triangles;
    std::vector<float> values;
    for (std::uint32_t o = 0; o < 3; ++o) {
      if (row[o] > 0) {
        triangles.push_back(o);
        values.push_back(row[o]);
      }
    }
    areas.append_row(triangles, values);
  }
  const ViewpointChannel channel = make_channel(areas, InputDistribution::uniform);
  EXPECT_NEAR(polygonal_dissimilarity_js(channel, 0, 1), 0.0, 1e-7);
  EXPECT_GT(polygonal_dissimilarity_js(channel, 0, 2), 0.01);
  EXPECT_NEAR(polygonal_dissimilarity_js(channel, 0, 2), polygonal_dissimilarity_js(channel, 2, 0),
              1e-12);
}

TEST(ReversedChannel, PolygonalInformationAveragesToChannelInformation) {
  const ViewpointChannel channel = random_channel(11);
  const std::vector<double> pmi = polygonal_mutual_information(channel);
  double sum = 0;
  for (std::size_t o = 0; o < pmi.size(); ++o) sum += channel.p_o[o] * pmi[o];
  EXPECT_NEAR(sum, channel_totals(channel).I_VO, 1e-9);
}

TEST(MeshSaliency, IsTheMeanDissimilarityToTheNeighbours) {
  const ViewpointChannel channel = random_channel(3);
  const auto neighbours = ring_neighbours(channel.triangle_count());
  const std::vector<double> saliency = mesh_saliency(channel, neighbours);
  ASSERT_EQ(saliency.size(), channel.triangle_count());
  for (std::uint32_t o = 0; o < saliency.size(); ++o) {
    double expected = 0;
    for (const std::uint32_t n : neighbours[o])
      expected += polygonal_dissimilarity_js(channel, o, n);
    expected /= static_cast<double>(neighbours[o].size());
    EXPECT_NEAR(saliency[o], expected, 1e-9) << o;
    EXPECT_GE(saliency[o], 0.0);
  }
}

TEST(MeshSaliency, TriangleWithoutNeighboursHasZeroSaliency) {
  const ViewpointChannel channel = random_channel(5);
  std::vector<std::vector<std::uint32_t>> neighbours(channel.triangle_count());
  neighbours[0] = {1};
  neighbours[1] = {0};
  const std::vector<double> saliency = mesh_saliency(channel, neighbours);
  EXPECT_NEAR(saliency[0], polygonal_dissimilarity(channel, 0, 1), 1e-9);
  EXPECT_NEAR(saliency[0], saliency[1], 1e-12);
  for (std::size_t o = 2; o < saliency.size(); ++o) EXPECT_EQ(saliency[o], 0.0);
}

TEST(ViewpointSaliency, PreservesTotalSaliencyOfSeenPolygons) {
  // sum_v p(v|o) = 1 for every seen polygon, so sum_v S(v) = sum_o S(o) over seen polygons (5.7).
  const ViewpointChannel channel = random_channel(9);
  const std::vector<double> polygon =
      mesh_saliency(channel, ring_neighbours(channel.triangle_count()));
  const std::vector<double> per_viewpoint = viewpoint_saliency(channel, polygon);
  ASSERT_EQ(per_viewpoint.size(), channel.viewpoint_count());
  double seen_total = 0;
  for (std::size_t o = 0; o < polygon.size(); ++o) {
    if (channel.p_o[o] > 0) seen_total += polygon[o];
  }
  EXPECT_NEAR(std::accumulate(per_viewpoint.begin(), per_viewpoint.end(), 0.0), seen_total, 1e-9);
}

TEST(ExtendedViewpointMutualInformation, ConstantImportanceGivesViewpointMutualInformation) {
  const ViewpointChannel channel = random_channel(13);
  const std::vector<double> importance(channel.triangle_count(), 2.5);
  const std::vector<double> evmi = extended_viewpoint_mutual_information(channel, importance);
  for (std::size_t v = 0; v < channel.viewpoint_count(); ++v) {
    // p(O|V) is stored in float, so sum_o p(o) is 1 only to ~1e-9.
    EXPECT_NEAR(evmi[v], viewpoint_mutual_information(channel, v), 1e-7) << v;
  }
}

TEST(ExtendedViewpointMutualInformation, LeavesZeroImportancePolygonsOut) {
  const ViewpointChannel channel = random_channel(17);
  std::vector<double> importance(channel.triangle_count(), 1.0);
  importance[0] = 0;
  importance[5] = 3;
  const std::vector<double> target = extended_target_distribution(channel, importance);
  EXPECT_EQ(target[0], 0.0);
  EXPECT_NEAR(std::accumulate(target.begin(), target.end(), 0.0), 1.0, 1e-12);
  // Scaling the importance does not change p'(O) (5.9).
  std::vector<double> scaled = importance;
  for (double& i : scaled) i *= 10;
  const auto evmi = extended_viewpoint_mutual_information(channel, importance);
  const auto evmi_scaled = extended_viewpoint_mutual_information(channel, scaled);
  for (std::size_t v = 0; v < evmi.size(); ++v) {
    EXPECT_TRUE(std::isfinite(evmi[v]));
    EXPECT_NEAR(evmi[v], evmi_scaled[v], 1e-9);
  }
  EXPECT_THROW(
      extended_target_distribution(channel, std::vector<double>(channel.triangle_count(), 0.0)),
      Error);
}

TEST(MeshSaliency, CreasesOfABoxAreMoreSalientThanItsFaces) {
  // Neighbours across a cube edge see different halves of the sphere; neighbours inside a face
  // see nearly the same viewpoints (5.6: the centre of a smooth region has low saliency).
  const Mesh box = make_box(1, 1, 1, 6);
  const ChannelAnalysis analysis = test::small_analysis(normalize_to_unit_sphere(box));
  const std::vector<double> saliency =
      mesh_saliency(analysis.channel, edge_adjacent_triangles(box));
  double crease = 0, flat = 0;
  std::size_t creases = 0, flats = 0;
  const auto extremes = [](const Vec3& p) {  // coordinates at +-1: 1 on a face, 2 on a cube edge
    return (std::abs(std::abs(p.x) - 1) < 1e-9) + (std::abs(std::abs(p.y) - 1) < 1e-9) +
           (std::abs(std::abs(p.z) - 1) < 1e-9);
  };
  for (std::size_t t = 0; t < box.triangles.size(); ++t) {
    EXPECT_GE(saliency[t], 0.0);
    int on_cube_edge = 0;
    for (const std::uint32_t v : box.triangles[t]) on_cube_edge += extremes(box.vertices[v]) >= 2;
    // Distance of the centroid to its face's border: the smallest 1 - |c| besides the face's own.
    const Vec3 c = triangle_centroid(box, t);
    double gaps[3] = {1 - std::abs(c.x), 1 - std::abs(c.y), 1 - std::abs(c.z)};
    std::sort(gaps, gaps + 3);
    if (on_cube_edge == 2) {
      crease += saliency[t];
      ++creases;
    } else if (gaps[1] > 0.5) {
      flat += saliency[t];
      ++flats;
    }
  }
  ASSERT_GT(creases, 0u);
  ASSERT_GT(flats, 0u);
  EXPECT_GT(crease / creases, 5 * flat / flats);
}

}  // namespace
}  // namespace vp
