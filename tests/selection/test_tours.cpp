// Properties of the guided and exploratory tours (thesis 4.2).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "channel/viewpoint_measures.h"
#include "selection/best_views.h"
#include "selection/tours.h"
#include "support/small_channel.h"

namespace vp {
namespace {

const ChannelAnalysis& shape_analysis() {
  static const ChannelAnalysis analysis = test::small_analysis(test::make_test_shape());
  return analysis;
}

void expect_walk(const ViewpointSphere& sphere, const Tour& tour) {
  ASSERT_FALSE(tour.path.empty());
  ASSERT_EQ(tour.ratio.size(), tour.path.size());
  const std::set<std::uint32_t> distinct(tour.path.begin(), tour.path.end());
  EXPECT_EQ(distinct.size(), tour.path.size()) << "a viewpoint is repeated";
  for (std::size_t k = 1; k < tour.path.size(); ++k) {
    const auto& around = sphere.neighbours[tour.path[k - 1]];
    EXPECT_NE(std::find(around.begin(), around.end(), tour.path[k]), around.end())
        << tour.path[k - 1] << " -> " << tour.path[k] << " is not a neighbour step";
  }
}

TEST(GuidedTour, VisitsEveryBestViewStepByStepWithoutRepetition) {
  const ChannelAnalysis& analysis = shape_analysis();
  const BestViewSelection six = select_best_views(analysis.channel, {6, 0.0});
  std::vector<std::uint32_t> best;
  for (const auto& view : six.views) best.push_back(view.id);
  const Tour tour = guided_tour(analysis.channel, analysis.sphere, best);
  expect_walk(analysis.sphere, tour);
  EXPECT_EQ(tour.path.front(), best.front());
  for (const std::uint32_t b : best) {
    EXPECT_NE(std::find(tour.path.begin(), tour.path.end(), b), tour.path.end()) << "missed " << b;
  }
  // The ratio of the first step is that of the best view alone.
  EXPECT_NEAR(tour.ratio.front(), six.views.front().ratio, 1e-9);
}

TEST(ExploratoryTour, StepsToNeighboursUntilTheRatioThreshold) {
  const ChannelAnalysis& analysis = shape_analysis();
  const Tour tour = exploratory_tour(analysis.channel, analysis.sphere, {0.25, 0});
  expect_walk(analysis.sphere, tour);
  const std::vector<double> vmi = all_viewpoint_mutual_information(analysis.channel);
  EXPECT_EQ(tour.path.front(),
            static_cast<std::uint32_t>(std::min_element(vmi.begin(), vmi.end()) - vmi.begin()));
  // It stops as soon as the threshold is met (or when it is stuck among visited viewpoints).
  for (std::size_t k = 0; k + 1 < tour.ratio.size(); ++k) EXPECT_GE(tour.ratio[k], 0.25);
  const auto& around = analysis.sphere.neighbours[tour.path.back()];
  const bool stuck = std::all_of(around.begin(), around.end(), [&](std::uint32_t n) {
    return std::find(tour.path.begin(), tour.path.end(), n) != tour.path.end();
  });
  EXPECT_TRUE(tour.ratio.back() < 0.25 || stuck);
}

TEST(ExploratoryTour, EachStepIsTheMostNovelNeighbour) {
  const ChannelAnalysis& analysis = shape_analysis();
  const ViewpointChannel& channel = analysis.channel;
  const Tour tour = exploratory_tour(channel, analysis.sphere, {0.0, 12});
  ASSERT_EQ(tour.path.size(), 12u);
  MergedViewpoint merged = empty_merge(channel.triangle_count());
  for (std::size_t k = 0; k + 1 < tour.path.size(); ++k) {
    merge_into(merged, channel, tour.path[k]);
    const double chosen = merged_mutual_information_with(merged, channel, tour.path[k + 1]);
    for (const std::uint32_t n : analysis.sphere.neighbours[tour.path[k]]) {
      if (std::find(tour.path.begin(), tour.path.begin() + k + 1, n) != tour.path.begin() + k + 1)
        continue;
      EXPECT_LE(chosen, merged_mutual_information_with(merged, channel, n) + 1e-12);
    }
  }
}

}  // namespace
}  // namespace vp
