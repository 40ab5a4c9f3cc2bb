// Information-theoretic ambient occlusion (6.1), viewpoint importance (6.2.1), colour AO (6.2.2).
#include <gtest/gtest.h>

#include <algorithm>

#include "channel/reversed_channel.h"
#include "common/error.h"
#include "mesh/procedural.h"
#include "occlusion/cup_regions.h"
#include "occlusion/information_ambient_occlusion.h"
#include "support/random_channel.h"
#include "support/small_channel.h"

namespace vp {
namespace {

TEST(InformationAmbientOcclusion, MapsPolygonalInformationOntoUnitRange) {
  const ViewpointChannel channel =
      make_channel(test::random_projected_areas(20, 60, 0.3, 4), InputDistribution::area);
  const std::vector<double> pmi = polygonal_mutual_information(channel);
  const std::vector<double> ao = information_ambient_occlusion(channel);
  ASSERT_EQ(ao.size(), channel.triangle_count());
  double low = 1, high = 0;
  for (std::size_t o = 0; o < ao.size(); ++o) {
    if (channel.p_o[o] <= 0) {
      EXPECT_EQ(ao[o], 0.0);
      continue;
    }
    low = std::min(low, ao[o]);
    high = std::max(high, ao[o]);
    for (std::size_t q = 0; q < ao.size(); ++q) {
      if (channel.p_o[q] > 0 && pmi[q] < pmi[o]) {
        EXPECT_GE(ao[q], ao[o]);  // more information, darker
      }
    }
  }
  EXPECT_NEAR(low, 0.0, 1e-12);
  EXPECT_NEAR(high, 1.0, 1e-12);
}

TEST(InformationAmbientOcclusion, CupCavityIsMoreOccludedThanItsOutside) {
  const Mesh cup = make_cup(1.0, 1.2, 0.1, 32);
  const auto regions = test::cup_regions(cup, 1.0, 0.1);
  const ChannelAnalysis analysis = test::small_analysis(normalize_to_unit_sphere(cup));
  const std::vector<double> ao = information_ambient_occlusion(analysis.channel);
  EXPECT_LT(test::region_mean(ao, regions, test::CupRegion::cavity),
            test::region_mean(ao, regions, test::CupRegion::outside) - 0.1);
}

TEST(InformationAmbientOcclusion, ViewImportanceMovesTheInputDistribution) {
  const std::vector<std::uint32_t> views{3, 7};
  const std::vector<double> importance = view_importance(10, views, 0.01);
  ASSERT_EQ(importance.size(), 10u);
  EXPECT_EQ(importance[3], 1.0);
  EXPECT_EQ(importance[7], 1.0);
  EXPECT_EQ(importance[0], 0.01);
  const ViewpointChannel channel =
      make_channel(test::random_projected_areas(10, 30, 0.5, 8), InputDistribution::uniform);
  const ViewpointChannel weighted = with_input_distribution(channel, importance);
  EXPECT_GT(weighted.p_v[3], 50 * weighted.p_v[0]);
  EXPECT_NE(information_ambient_occlusion(weighted), information_ambient_occlusion(channel));
}

TEST(ColorAmbientOcclusion, BlackEnvironmentGivesTheGreyOcclusion) {
  const ViewpointChannel channel =
      make_channel(test::random_projected_areas(20, 40, 0.4, 6), InputDistribution::area);
  const std::vector<double> grey = information_ambient_occlusion(channel);
  const std::vector<Rgb> black =
      color_ambient_occlusion(channel, std::vector<Rgb>(20, Rgb{0, 0, 0}));
  // Uniform grey light c: I_a = (1 - c) I(o,V) <= I(o,V), so each channel is at least as open.
  const std::vector<Rgb> lit =
      color_ambient_occlusion(channel, std::vector<Rgb>(20, Rgb{0.2, 0.5, 0.8}));
  for (std::size_t o = 0; o < grey.size(); ++o) {
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(black[o][a], grey[o], 1e-9);
    if (channel.p_o[o] <= 0) continue;
    EXPECT_GE(lit[o][0] + 1e-12, grey[o]);
    EXPECT_GE(lit[o][1] + 1e-12, lit[o][0]);
    EXPECT_GE(lit[o][2] + 1e-12, lit[o][1]);
  }
}

TEST(ColorAmbientOcclusion, EquirectangularImageLandsOnTheRightViewpoints) {
  // Top half red (north, +Z), bottom half blue.
  const int width = 64, height = 32;
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(width) * height * 3, 0);
  for (int row = 0; row < height; ++row) {
    for (int column = 0; column < width; ++column) {
      const std::size_t i = (static_cast<std::size_t>(row) * width + column) * 3;
      rgb[i + (row < height / 2 ? 0 : 2)] = 255;
    }
  }
  const ViewpointSphere sphere = make_viewpoint_sphere(2);
  const std::vector<Rgb> colors = equirectangular_viewpoint_colors(sphere, width, height, rgb);
  ASSERT_EQ(colors.size(), sphere.size());
  for (std::size_t v = 0; v < sphere.size(); ++v) {
    const double z = sphere.positions[v].z / sphere.radius;
    if (z > 0.2) {
      EXPECT_NEAR(colors[v][0], 1.0, 1e-9);
      EXPECT_NEAR(colors[v][2], 0.0, 1e-9);
    } else if (z < -0.2) {
      EXPECT_NEAR(colors[v][0], 0.0, 1e-9);
      EXPECT_NEAR(colors[v][2], 1.0, 1e-9);
    }
  }
  EXPECT_THROW(equirectangular_viewpoint_colors(sphere, width, height + 1, rgb), Error);
}

}  // namespace
}  // namespace vp
