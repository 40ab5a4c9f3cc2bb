// The identities of the viewpoint channel (thesis 2.1, 3.1-3.4, 5.1), on several meshes, both input
// distributions and both estimators.
#include <gtest/gtest.h>

#include <numeric>

#include "channel/information.h"
#include "channel/reversed_channel.h"
#include "channel/viewpoint_measures.h"
#include "channel_fixtures.h"
#include "common/error.h"
#include "mesh/load_mesh.h"
#include "mesh/procedural.h"
#include "support/test_paths.h"

namespace vp {
namespace {

struct Case {
  std::string name;
  Mesh mesh;
  InputDistribution input;
  Estimator estimator;
};

Mesh two_objects() {
  Mesh m = make_torus(1.0, 0.3, 24, 12);
  Mesh c = make_cup(0.5, 0.8, 0.1, 16);
  translate_mesh(c, {1.8, 0, 0});
  append_mesh(m, c);
  return m;
}

std::vector<Case> cases() {
  return {{"cube_area_image", make_cube(), InputDistribution::area, Estimator::image},
          {"cup_uniform_image", make_cup(1, 1.4, 0.15, 24), InputDistribution::uniform,
           Estimator::image},
          {"torus_cup_area_object", two_objects(), InputDistribution::area, Estimator::object},
          {"box_uniform_object", make_box(1, 0.5, 0.2, 3), InputDistribution::uniform,
           Estimator::object}};
}

class ChannelIdentities : public ::testing::TestWithParam<int> {
 protected:
  static void SetUpTestSuite() {
    for (const auto& c : cases()) {
      auto s = test::small_settings();
      s.input = c.input;
      s.visibility.estimator = c.estimator;
      s.visibility.object_samples = 4;
      channels_.push_back(test::channel_of(c.mesh, s));
    }
  }
  static void TearDownTestSuite() { channels_.clear(); }
  const ChannelAnalysis& analysis() const { return channels_[GetParam()]; }
  const ViewpointChannel& channel() const { return analysis().channel; }
  static std::vector<ChannelAnalysis> channels_;
};
std::vector<ChannelAnalysis> ChannelIdentities::channels_;

TEST_P(ChannelIdentities, DistributionsAreNormalized) {
  const auto& ch = channel();
  EXPECT_NEAR(std::accumulate(ch.p_v.begin(), ch.p_v.end(), 0.0), 1.0, 1e-12);
  EXPECT_NEAR(std::accumulate(ch.p_o.begin(), ch.p_o.end(), 0.0), 1.0, 1e-6);
  for (std::size_t v = 0; v < ch.viewpoint_count(); ++v) {
    const auto row = ch.conditional.row_areas(v);
    EXPECT_NEAR(std::accumulate(row.begin(), row.end(), 0.0), 1.0, 1e-5);
  }
}

TEST_P(ChannelIdentities, EntropyDecomposes) {
  // H(O) = H(O|V) + I(V,O)
  const auto t = channel_totals(channel());
  EXPECT_GT(t.I_VO, 0);
  EXPECT_NEAR(t.H_O, t.H_O_given_V + t.I_VO, 1e-5);
}

TEST_P(ChannelIdentities, MutualInformationIsTheMeanVmiAndSymmetric) {
  const auto& ch = channel();
  const auto vmi = all_viewpoint_mutual_information(ch);
  double mean = 0;
  for (std::size_t v = 0; v < vmi.size(); ++v) mean += ch.p_v[v] * vmi[v];
  const double i_vo = channel_totals(ch).I_VO;
  EXPECT_NEAR(i_vo, mean, 1e-9);                             // I(V,O) = sum p(v) I(v,O)
  EXPECT_NEAR(reversed_mutual_information(ch), i_vo, 1e-5);  // I(V,O) = I(O,V)
  for (const double x : vmi) EXPECT_GE(x, -1e-9);
  // I(V,O) <= min(H(V), H(O))
  EXPECT_LE(i_vo, input_entropy(ch) + 1e-9);
}

TEST_P(ChannelIdentities, DissimilarityFormsAgree) {
  const auto& ch = channel();
  const auto& sphere = analysis().sphere;
  for (std::size_t v = 0; v < ch.viewpoint_count(); v += 7) {
    EXPECT_NEAR(viewpoint_dissimilarity(ch, v, v), 0.0, 1e-6);
    for (const auto u : sphere.neighbours[v]) {
      const double merging = viewpoint_dissimilarity(ch, v, u);
      EXPECT_NEAR(merging, viewpoint_dissimilarity_js(ch, v, u), 1e-6);  // (3.8) = (3.9)
      EXPECT_NEAR(merging, viewpoint_dissimilarity(ch, u, v), 1e-9);     // symmetric
      EXPECT_GE(merging, -1e-9);
    }
  }
}

TEST_P(ChannelIdentities, MergingLosesExactlyTheDissimilarity) {
  // delta I = p(v^) D(vi,vj), eq. (3.7), and merging everything leaves I(V^,O) = 0.
  const auto& ch = channel();
  const double i_vo = channel_totals(ch).I_VO;
  const std::size_t vi = 3, vj = analysis().sphere.neighbours[3][0];
  MergedViewpoint pair = empty_merge(ch.triangle_count());
  merge_into(pair, ch, vi);
  merge_into(pair, ch, vj);
  const double after = i_vo - ch.p_v[vi] * viewpoint_mutual_information(ch, vi) -
                       ch.p_v[vj] * viewpoint_mutual_information(ch, vj) +
                       pair.p * merged_mutual_information(pair, ch);
  EXPECT_NEAR(i_vo - after, pair.p * viewpoint_dissimilarity(ch, vi, vj), 1e-6);

  MergedViewpoint all = empty_merge(ch.triangle_count());
  for (std::size_t v = 0; v < ch.viewpoint_count(); ++v) {
    // The look-ahead agrees with merging for real.
    const double predicted = merged_mutual_information_with(all, ch, v);
    merge_into(all, ch, v);
    EXPECT_NEAR(predicted, merged_mutual_information(all, ch), 1e-9);
  }
  EXPECT_NEAR(all.p, 1.0, 1e-12);
  EXPECT_NEAR(merged_mutual_information(all, ch), 0.0, 1e-6);
}

TEST_P(ChannelIdentities, PolygonSideIsBayesOfTheViewpointSide) {
  const auto& ch = channel();
  const auto pmi = polygonal_mutual_information(ch);
  for (std::size_t o = 0; o < ch.triangle_count();
       o += std::max<std::size_t>(1, ch.triangle_count() / 20)) {
    const auto p_v_given_o = viewpoint_given_polygon(ch, o);
    if (!(ch.p_o[o] > 0)) continue;
    EXPECT_NEAR(std::accumulate(p_v_given_o.begin(), p_v_given_o.end(), 0.0), 1.0, 1e-5);
    EXPECT_NEAR(pmi[o], kl_divergence(p_v_given_o, ch.p_v), 1e-6);  // (5.2) as KL(p(V|o)|p(V))
  }
}

INSTANTIATE_TEST_SUITE_P(Meshes, ChannelIdentities, ::testing::Range(0, 4), [](const auto& p) {
  return cases()[static_cast<std::size_t>(p.param)].name;
});

TEST(ChannelInputs, CallerImportanceAndRebuiltOutput) {
  auto a = test::channel_of(make_box(1, 0.5, 0.3, 2));
  std::vector<double> importance(a.channel.viewpoint_count(), 0.0);
  importance[5] = 2.0;
  importance[9] = 2.0;
  const auto weighted = with_input_distribution(a.channel, importance);
  EXPECT_NEAR(weighted.p_v[5], 0.5, 1e-12);
  EXPECT_NEAR(weighted.p_v[0], 0.0, 1e-12);
  // Two viewpoints: I(V,O) is the JS divergence of their rows with equal weights.
  EXPECT_NEAR(channel_totals(weighted).I_VO, viewpoint_dissimilarity_js(weighted, 5, 9), 1e-6);
  std::vector<double> zeros(a.channel.viewpoint_count(), 0.0);
  EXPECT_THROW(with_input_distribution(a.channel, zeros), Error);
  EXPECT_THROW(with_input_distribution(a.channel, std::vector<double>(3, 1.0)), Error);
}

TEST(ChannelOnNpmMeshes, IdentitiesOnTheBunny) {
  VP_GENERATED_OR_SKIP(path, "bunny.obj");
  const auto a = test::channel_of(load_mesh_file(path).mesh);
  const auto t = channel_totals(a.channel);
  EXPECT_NEAR(t.H_O, t.H_O_given_V + t.I_VO, 1e-5);
  EXPECT_NEAR(reversed_mutual_information(a.channel), t.I_VO, 1e-5);
}

}  // namespace
}  // namespace vp
