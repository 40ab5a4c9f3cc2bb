// The lazy evaluation of the greedy selections (best views 4.1, exploratory tour 4.2.2) against
// scoring every candidate by the direct definitions: I(v^,O) of (3.4) on the merged p(O|v^) of
// (3.5, 3.6), and the EVMI of (5.8). Same choices, same values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "channel/viewpoint_measures.h"
#include "selection/best_views.h"
#include "selection/least_score.h"
#include "selection/mutual_information_merge.h"
#include "selection/tours.h"
#include "sphere/viewpoint_sphere.h"
#include "support/random_channel.h"

namespace vp {
namespace {

/// The rows of p(O|v) are floats, each summing to 1 within ~1e-7, which the merge's
/// I(v^,O) = S/p(v^) - log2 p(v^) takes as exact: values agree with the dense sums to this.
constexpr double kFloatRows = 1e-6;

/// KL(p(O|v^) | q) over the triangles with q > 0, p(O|v^) the merge of `merged` by (3.5, 3.6),
/// summed densely: eq. (3.4) with q = p(O), eq. (5.8) with q = p'(O).
double direct_merged_divergence(const ViewpointChannel& channel,
                                const std::vector<std::uint32_t>& merged,
                                const std::vector<double>& q) {
  std::vector<double> w(channel.triangle_count(), 0.0);
  double p = 0;
  for (const std::uint32_t v : merged) {
    const auto tris = channel.conditional.row_triangles(v);
    const auto probs = channel.conditional.row_areas(v);
    for (std::size_t k = 0; k < tris.size(); ++k) w[tris[k]] += channel.p_v[v] * probs[k];
    p += channel.p_v[v];
  }
  double kl = 0;
  for (std::size_t o = 0; o < w.size(); ++o) {
    if (w[o] > 0 && q[o] > 0) kl += (w[o] / p) * std::log2(w[o] / p / q[o]);
  }
  return kl;
}

/// Greedy best views scoring every unselected viewpoint by the direct divergence (lowest id on
/// ties), with no stopping threshold.
std::vector<std::uint32_t> direct_best_views(const ViewpointChannel& channel, std::size_t count,
                                             const std::vector<double>& q) {
  std::vector<std::uint32_t> chosen;
  while (chosen.size() < count) {
    std::uint32_t best = 0;
    double least = std::numeric_limits<double>::infinity();
    for (std::uint32_t v = 0; v < channel.viewpoint_count(); ++v) {
      if (channel.p_v[v] <= 0 || std::find(chosen.begin(), chosen.end(), v) != chosen.end()) {
        continue;
      }
      std::vector<std::uint32_t> with = chosen;
      with.push_back(v);
      const double score = direct_merged_divergence(channel, with, q);
      if (score < least - 1e-12) {
        least = score;
        best = v;
      }
    }
    if (!std::isfinite(least)) break;
    chosen.push_back(best);
  }
  return chosen;
}

/// Projected areas of `base` with each of the first `copies` rows repeated right after it, so that
/// two viewpoints tie exactly.
ProjectedAreas with_repeated_rows(const ProjectedAreas& base, std::size_t copies) {
  ProjectedAreas areas;
  areas.triangle_count = base.triangle_count;
  areas.view_solid_angle = base.view_solid_angle;
  for (std::size_t v = 0; v < base.viewpoint_count(); ++v) {
    areas.append_row(base.row_triangles(v), base.row_areas(v));
    if (v < copies) areas.append_row(base.row_triangles(v), base.row_areas(v));
  }
  return areas;
}

TEST(LeastScore, EqualsTheArgminOfEveryScoreWithTheFirstOnTies) {
  std::mt19937 random(5);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t count = 1 + random() % 40;
    std::vector<std::uint32_t> candidates(count);
    std::vector<double> exact(100), slack(100);
    for (std::size_t i = 0; i < count; ++i) {
      candidates[i] = static_cast<std::uint32_t>(random() % 100);
      // Few distinct values, so that ties are common.
      exact[candidates[i]] = static_cast<double>(random() % 8);
      slack[candidates[i]] = (random() % 3) * 2.5;
    }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    std::shuffle(candidates.begin(), candidates.end(), random);
    const CandidateScore score{[&](std::uint32_t v) { return exact[v] - slack[v]; },
                               [&](std::uint32_t v) { return exact[v]; }};
    std::size_t expected = 0;
    for (std::size_t i = 1; i < candidates.size(); ++i) {
      if (exact[candidates[i]] < exact[candidates[expected]]) expected = i;
    }
    EXPECT_EQ(least_score(candidates, score), expected) << "trial " << trial;
  }
  EXPECT_EQ(least_score({}, {}), 0u);
}

TEST(MutualInformationMerge, ScoresAreTheDirectDefinitionAndBoundsNeverExceedThem) {
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    const ViewpointChannel channel = make_channel(
        test::random_projected_areas(30, 60, 0.1 + 0.1 * seed, seed), InputDistribution::area);
    const std::vector<double> vmi = all_viewpoint_mutual_information(channel);
    MutualInformationMerge merge(channel, vmi);
    std::vector<std::uint32_t> merged;
    std::mt19937 random(seed);
    for (int step = 0; step < 12; ++step) {
      for (std::uint32_t v = 0; v < channel.viewpoint_count(); ++v) {
        const double bound = merge.lower_bound(v);  // from an earlier step, or the empty merge
        if (random() % 3 == 0) continue;            // this one keeps its older bound
        std::vector<std::uint32_t> with = merged;
        with.push_back(v);
        const double score = merge.with(v);
        EXPECT_NEAR(score, direct_merged_divergence(channel, with, channel.p_o), kFloatRows)
            << "seed " << seed << " step " << step << " v " << v;
        EXPECT_LE(bound, score + 1e-12) << "seed " << seed << " step " << step << " v " << v;
      }
      const auto v = static_cast<std::uint32_t>(random() % channel.viewpoint_count());
      merge.add(v);
      merged.push_back(v);
      EXPECT_NEAR(merge.value(), direct_merged_divergence(channel, merged, channel.p_o),
                  kFloatRows);
    }
  }
}

TEST(MutualInformationMerge, EmptyMergeBoundIsTheSingleViewScore) {
  const ViewpointChannel channel =
      make_channel(test::random_projected_areas(25, 40, 0.3, 9), InputDistribution::area);
  const std::vector<double> vmi = all_viewpoint_mutual_information(channel);
  MutualInformationMerge merge(channel, vmi);
  for (std::uint32_t v = 0; v < channel.viewpoint_count(); ++v) {
    const double bound = merge.lower_bound(v);
    const double score = merge.with(v);
    EXPECT_NEAR(bound, score, 1e-12) << v;
    EXPECT_NEAR(score, vmi[v], kFloatRows) << v;
  }
}

TEST(BestViews, LazySelectionEqualsScoringEveryViewpoint) {
  for (std::uint32_t seed = 1; seed <= 8; ++seed) {
    const ProjectedAreas areas = with_repeated_rows(
        test::random_projected_areas(40, 80, 0.05 + 0.05 * seed, 100 + seed), seed % 3);
    const ViewpointChannel channel = make_channel(areas, InputDistribution::uniform);
    const std::size_t count = 10;
    const BestViewSelection selection = select_best_views(channel, {count, 0.0});
    const std::vector<std::uint32_t> expected = direct_best_views(channel, count, channel.p_o);
    std::vector<std::uint32_t> chosen;
    std::vector<std::uint32_t> so_far;
    for (const SelectedView& view : selection.views) {
      chosen.push_back(view.id);
      so_far.push_back(view.id);
      EXPECT_NEAR(view.vmi_merged, direct_merged_divergence(channel, so_far, channel.p_o),
                  kFloatRows);
    }
    EXPECT_EQ(chosen, expected) << "seed " << seed;
  }
}

TEST(BestViews, LazyTargetSelectionEqualsScoringEveryViewpoint) {
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    const ViewpointChannel channel =
        make_channel(test::random_projected_areas(35, 70, 0.1 + 0.05 * seed, 200 + seed),
                     InputDistribution::area);
    std::mt19937 random(seed);
    std::vector<double> target(channel.triangle_count());
    double sum = 0;
    for (double& t : target) {
      t = (random() % 5 == 0) ? 0.0 : 0.1 + static_cast<double>(random() % 100);
      sum += t;
    }
    for (double& t : target) t /= sum;
    const std::size_t count = 8;
    const BestViewSelection selection = select_best_views(channel, {count, 0.0}, target);
    std::vector<std::uint32_t> chosen;
    for (const SelectedView& view : selection.views) chosen.push_back(view.id);
    EXPECT_EQ(chosen, direct_best_views(channel, count, target)) << "seed " << seed;
  }
}

TEST(ExploratoryTour, LazyStepsEqualScoringEveryNeighbour) {
  const ViewpointSphere sphere = make_viewpoint_sphere(1);  // 42 viewpoints
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    const ViewpointChannel channel = make_channel(
        test::random_projected_areas(sphere.size(), 90, 0.05 + 0.05 * seed, 300 + seed),
        InputDistribution::area);
    ExploratoryTourSettings settings;
    settings.ratio_threshold = 0.0;
    settings.max_steps = 20;
    const Tour tour = exploratory_tour(channel, sphere, settings);
    // Each step: the unvisited neighbour of least direct I(v^,O), the first on ties.
    std::vector<std::uint32_t> visited{tour.path[0]};
    for (std::size_t k = 1; k < tour.path.size(); ++k) {
      std::uint32_t expected = tour.path[k - 1];
      double least = std::numeric_limits<double>::infinity();
      for (const std::uint32_t n : sphere.neighbours[tour.path[k - 1]]) {
        if (std::find(visited.begin(), visited.end(), n) != visited.end()) continue;
        std::vector<std::uint32_t> with = visited;
        with.push_back(n);
        const double score = direct_merged_divergence(channel, with, channel.p_o);
        if (score < least - 1e-12) {
          least = score;
          expected = n;
        }
      }
      EXPECT_EQ(tour.path[k], expected) << "seed " << seed << " step " << k;
      visited.push_back(tour.path[k]);
    }
  }
}

}  // namespace
}  // namespace vp
