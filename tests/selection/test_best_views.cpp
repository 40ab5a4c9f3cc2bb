// Properties of the greedy N best views and the viewpoint clustering (thesis 4.1).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "channel/viewpoint_measures.h"
#include "mesh/adjacency.h"
#include "saliency/mesh_saliency.h"
#include "selection/best_views.h"
#include "selection/viewpoint_clustering.h"
#include "support/random_channel.h"
#include "support/small_channel.h"

namespace vp {
namespace {

const ChannelAnalysis& shape_analysis() {
  static const ChannelAnalysis analysis = test::small_analysis(test::make_test_shape());
  return analysis;
}

TEST(BestViews, RatioFallsMonotonicallyToZeroWhenEveryViewpointIsMerged) {
  const ViewpointChannel& channel = shape_analysis().channel;
  const BestViewSelection all = select_best_views(channel, {channel.viewpoint_count(), 0.0});
  std::size_t seeing = 0;
  for (const double p : channel.p_v) seeing += p > 0;
  ASSERT_EQ(all.views.size(), seeing);
  EXPECT_NEAR(all.total, channel_totals(channel).I_VO, 1e-12);
  // While the merge is far from p(O) (the working range of the 0.1 threshold) every greedy view
  // lowers the ratio. Past that, one more view can overshoot a nearly balanced merge, so the ratio
  // is not monotone there; what always falls is the information of the clustered channel,
  // I(V^,O) = p(v^) I(v^,O) + sum of the unmerged p(v) I(v,O) (data processing inequality, 3.7).
  for (std::size_t k = 1; k < all.views.size() && all.views[k - 1].ratio >= 0.1; ++k) {
    EXPECT_LT(all.views[k].ratio, all.views[k - 1].ratio) << "view " << k;
  }
  const std::vector<double> vmi = all_viewpoint_mutual_information(channel);
  double unmerged = 0;
  for (std::size_t v = 0; v < vmi.size(); ++v) unmerged += channel.p_v[v] * vmi[v];
  double merged_p = 0;
  double previous = all.total;
  for (const auto& view : all.views) {
    unmerged -= channel.p_v[view.id] * vmi[view.id];
    merged_p += channel.p_v[view.id];
    const double clustered = merged_p * view.vmi_merged + unmerged;
    EXPECT_LE(clustered, previous + 1e-6);
    previous = clustered;
  }
  EXPECT_NEAR(all.views.back().ratio, 0.0, 1e-6);
  EXPECT_NEAR(all.views.back().vmi_merged, 0.0, 1e-6);
  std::set<std::uint32_t> ids;
  for (const auto& view : all.views) ids.insert(view.id);
  EXPECT_EQ(ids.size(), all.views.size());
}

TEST(BestViews, FirstViewIsTheMinimumOfViewpointMutualInformation) {
  const ViewpointChannel& channel = shape_analysis().channel;
  const std::vector<double> vmi = all_viewpoint_mutual_information(channel);
  const BestViewSelection six = select_best_views(channel, {6, 0.0});
  ASSERT_EQ(six.views.size(), 6u);
  const auto minimum = std::min_element(vmi.begin(), vmi.end());
  EXPECT_EQ(six.views[0].id, static_cast<std::uint32_t>(minimum - vmi.begin()));
  EXPECT_NEAR(six.views[0].vmi, *minimum, 1e-12);
  EXPECT_NEAR(six.views[0].vmi_merged, *minimum, 1e-6);  // float rows
  for (const auto& view : six.views) EXPECT_NEAR(view.vmi, vmi[view.id], 1e-12);
}

TEST(BestViews, StopsAtTheRatioThreshold) {
  const ViewpointChannel& channel = shape_analysis().channel;
  const BestViewSelection selection = select_best_views(channel, {channel.viewpoint_count(), 0.2});
  ASSERT_GE(selection.views.size(), 2u);
  EXPECT_LT(selection.views.back().ratio, 0.2);
  EXPECT_GE(selection.views[selection.views.size() - 2].ratio, 0.2);
}

TEST(BestViews, TargetPOGivesThePlainSelection) {
  const ViewpointChannel& channel = shape_analysis().channel;
  const BestViewSelection plain = select_best_views(channel, {6, 0.0});
  const BestViewSelection targeted = select_best_views(channel, {6, 0.0}, channel.p_o);
  ASSERT_EQ(plain.views.size(), targeted.views.size());
  EXPECT_NEAR(plain.total, targeted.total, 1e-6);
  for (std::size_t k = 0; k < plain.views.size(); ++k) {
    EXPECT_EQ(plain.views[k].id, targeted.views[k].id);
    EXPECT_NEAR(plain.views[k].vmi_merged, targeted.views[k].vmi_merged, 1e-6);
  }
}

TEST(BestViews, SaliencyDrivenSelectionMinimizesExtendedInformation) {
  const ChannelAnalysis& analysis = shape_analysis();
  const ViewpointChannel& channel = analysis.channel;
  const Mesh mesh = test::make_test_shape();
  const std::vector<double> saliency = mesh_saliency(channel, edge_adjacent_triangles(mesh));
  const std::vector<double> target = extended_target_distribution(channel, saliency);
  const BestViewSelection selection = select_best_views(channel, {4, 0.0}, target);
  ASSERT_EQ(selection.views.size(), 4u);
  const std::vector<double> evmi = extended_viewpoint_mutual_information(channel, saliency);
  const auto minimum = std::min_element(evmi.begin(), evmi.end());
  EXPECT_EQ(selection.views[0].id, static_cast<std::uint32_t>(minimum - evmi.begin()));
  EXPECT_NEAR(selection.views[0].vmi, *minimum, 1e-9);
  EXPECT_NEAR(selection.views[0].vmi_merged, *minimum, 1e-9);
}

TEST(ViewpointClustering, PartitionsEveryViewpointAroundTheSelectedViews) {
  const ViewpointChannel& channel = shape_analysis().channel;
  const BestViewSelection six = select_best_views(channel, {6, 0.0});
  std::vector<std::uint32_t> centroids;
  for (const auto& view : six.views) centroids.push_back(view.id);
  const std::vector<std::uint32_t> cluster = cluster_viewpoints(channel, centroids);
  ASSERT_EQ(cluster.size(), channel.viewpoint_count());
  std::vector<std::size_t> sizes(centroids.size(), 0);
  for (std::size_t v = 0; v < cluster.size(); ++v) {
    ASSERT_LT(cluster[v], centroids.size());
    ++sizes[cluster[v]];
    // Nearest by JS divergence (3.9).
    const double own = viewpoint_dissimilarity_js(channel, v, centroids[cluster[v]]);
    for (const std::uint32_t c : centroids) {
      EXPECT_LE(own, viewpoint_dissimilarity_js(channel, v, c) + 1e-12);
    }
  }
  for (std::uint32_t c = 0; c < centroids.size(); ++c) {
    EXPECT_EQ(cluster[centroids[c]], c);
    EXPECT_GE(sizes[c], 1u);
  }
}

TEST(BestViews, HandMadeChannelReachesZeroToo) {
  const ViewpointChannel channel =
      make_channel(test::random_projected_areas(15, 25, 0.5, 21), InputDistribution::uniform);
  const BestViewSelection all = select_best_views(channel, {15, 0.0});
  ASSERT_EQ(all.views.size(), 15u);
  EXPECT_NEAR(all.views.back().ratio, 0.0, 1e-6);
}

}  // namespace
}  // namespace vp
