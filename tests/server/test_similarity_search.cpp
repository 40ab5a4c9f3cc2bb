// The query path: the k best kept right, the low-band bound below D and above the features' bound,
// and the multi-step search giving exhaustive registration's answer when its budget lets it finish,
// from the in-memory index alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <string>

#include "index/feature_distance.h"
#include "model_names.h"
#include "query/best_matches.h"
#include "query/low_band_bound.h"
#include "query/similarity_search.h"
#include "signature_collection.h"

namespace vp::server {
namespace {

using vp::test::Collection;
using vp::test::named;

// Eighty members of eight classes, "m0" to "m79".
void insert_eighty(const Collection& c, ModelIndex& index) {
  for (unsigned i = 0; i < 80; ++i) index.insert({named("m", i), "n", c.member(i % 8, 3 * i)});
}

TEST(BestMatches, KeepsTheKBestWithTiesInOrder) {
  BestMatches<int> best(3);
  EXPECT_FALSE(best.proves_exact(1e9));  // fewer than k: nothing is proven
  for (const auto& [item, d] : std::vector<std::pair<int, double>>{
           {7, 5.0}, {3, 1.0}, {9, 4.0}, {1, 4.0}, {8, 9.0}, {2, 0.5}}) {
    best.offer(item, d);
  }
  EXPECT_EQ(best.size(), 3u);
  EXPECT_TRUE(best.proves_exact(4.0));  // the third best is 4: a bound of 4 cannot beat it
  EXPECT_FALSE(best.proves_exact(3.9));
  EXPECT_EQ(std::move(best).take(), (std::vector<int>{2, 3, 1}));  // 1 before 9 at d = 4
  BestMatches<int> none(0);
  none.offer(1, 1.0);
  EXPECT_TRUE(none.proves_exact(0));
  EXPECT_TRUE(std::move(none).take().empty());
}

TEST(LowBandBound, LiesBetweenTheFeatureBoundAndD) {
  for (bool shared : {true, false}) {
    SimilaritySettings settings;
    settings.shared_rotation = shared;
    settings.weights = {{SphereKind::vmi, 0.7, 1}, {SphereKind::saliency, 0.3, 2}};
    const Collection c(settings);
    const LowBandBound bound(c.comparer, 3);
    std::size_t tighter = 0;
    for (unsigned i = 0; i < 12; ++i) {
      const HarmonicSignature a = c.member(i % 3, i), b = c.member((i + 1) % 4, 100 + i);
      const double d = c.comparer.compare(a, b).d;
      const auto fa = c.comparer.features(a), fb = c.comparer.features(b);
      double features = 0;
      for (std::size_t j = 0; j < fa.size(); ++j) features += (fa[j] - fb[j]) * (fa[j] - fb[j]);
      const double low = bound(a, b);
      EXPECT_LE(low, d * (1 + 1e-6)) << "pair " << i;
      if (low > std::sqrt(features) * 1.05) ++tighter;
      EXPECT_NEAR(bound(a, a), 0, 1e-5 * d);  // float sums
    }
    EXPECT_GE(tighter, 10u) << "the low bands should bound D much better than band norms";
  }
}

// Stopped at `enough`, a bound is still below D and at least `enough`; below it, it is the
// whole bound; its floors are each sphere's own bound of D_s and add up to it (each on its own
// rotation).
TEST(LowBandBound, StopsOnlyOnceItReachesWhatIsEnough) {
  SimilaritySettings settings;
  settings.weights = {
      {SphereKind::vmi, 0.5, 1}, {SphereKind::kullback, 0.3, 1}, {SphereKind::area, 0.2, 2}};
  const Collection c(settings);
  const LowBandBound bound(c.comparer, 3);
  std::size_t cut_short = 0;
  for (unsigned i = 0; i < 10; ++i) {
    const HarmonicSignature a = c.member(i % 3, i), b = c.member((i + 1) % 4, 200 + i);
    const Dissimilarity d = c.comparer.compare(a, b);
    const LowBandBound::Query query = bound.prepare(a);
    LowBandBound::Detail whole;
    const double full = bound(query, b, std::numeric_limits<double>::infinity(), &whole);
    EXPECT_EQ(whole.searches, 3u);
    double sum = 0;
    for (const SphereWeight& w : settings.weights) {
      const double floor = whole.floors[static_cast<std::size_t>(w.kind)];
      EXPECT_LE(floor, d.find(w.kind)->distance * (1 + 1e-6)) << sphere_name(w.kind);
      sum += w.weight * floor / w.scale;
    }
    EXPECT_NEAR(sum, full, 1e-9 * full);
    for (const double share : {0.3, 0.7, 0.95, 1.5}) {
      LowBandBound::Detail part;
      const double lazy = bound(query, b, share * full, &part);
      EXPECT_LE(lazy, d.d * (1 + 1e-6));
      if (share > 1) {
        EXPECT_NEAR(lazy, full, 1e-9 * full);
      } else {
        EXPECT_GE(lazy, share * full * (1 - 1e-12));
      }
      if (part.searches < whole.searches) ++cut_short;
    }
  }
  EXPECT_GE(cut_short, 10u) << "a low enough threshold should spare searches";
}

// Within a budget the search registers the `candidates` best-bounded of the `bounds` nearest by
// features and keeps the k best of them (or proves it has the k best): cutting the bounds and the
// registrations of hopeless candidates short must not change that answer.
// Newton's method from the low bands' rotations (Comparer::refine_unless): at least the
// registration's D (a rotation's D, and the registration finds the best), equal to it for most
// pairs; with no start known, the registration itself; stopped only once it is out of reach.
TEST(LowBandBound, ItsRotationsStartRegistrationsInTheirBasins) {
  for (bool shared : {false, true}) {
    SimilaritySettings settings;
    settings.shared_rotation = shared;
    settings.weights = {
        {SphereKind::vmi, 0.5, 1}, {SphereKind::kullback, 0.3, 1}, {SphereKind::area, 0.2, 2}};
    const Collection c(settings);
    const LowBandBound bound(c.comparer);
    std::size_t same = 0, pairs = 0;
    for (unsigned i = 0; i < 12; ++i) {
      // Half the pairs of one class (the neighbours a search ranks), half of two.
      const HarmonicSignature a = c.member(i % 4, i), b = c.member((i + i % 2) % 4, 300 + i);
      const double d = c.comparer.compare(a, b).d;
      LowBandBound::Detail detail;
      bound(bound.prepare(a), b, std::numeric_limits<double>::infinity(), &detail);
      for (const SphereWeight& w : settings.weights) {
        EXPECT_TRUE(detail.starts[static_cast<std::size_t>(w.kind)].known);
      }
      constexpr double unlimited = std::numeric_limits<double>::infinity();
      const auto refined = c.comparer.refine_unless(a, b, detail.starts, unlimited, detail.floors);
      ASSERT_TRUE(refined);
      EXPECT_GE(*refined, d * (1 - 1e-9)) << "pair " << i;
      same += *refined <= d * (1 + 1e-9);
      ++pairs;
      const auto unknown = c.comparer.refine_unless(a, b, SphereStarts{}, unlimited, {});
      ASSERT_TRUE(unknown);
      EXPECT_NEAR(*unknown, d, 1e-9 * d) << "pair " << i;
      if (!shared) {  // stops once the spheres registered reach what is enough
        EXPECT_FALSE(c.comparer.refine_unless(a, b, detail.starts, 0.5 * *refined, {}));
        EXPECT_TRUE(c.comparer.refine_unless(a, b, detail.starts, 2 * *refined, {}));
      }
    }
    EXPECT_GE(same, pairs * 3 / 4) << "shared " << shared;
  }
}

TEST(SimilaritySearch, CuttingLosersShortKeepsTheBudgetedAnswer) {
  const Collection c;
  ModelIndex index(c.comparer);
  insert_eighty(c, index);
  const SearchBudget budget{8, 30, 0, 0};  // features straight to the bounds, and to the grid
  const SimilaritySearch search(c.comparer, budget, index);
  const LowBandBound bound(c.comparer);
  for (unsigned q = 0; q < 5; ++q) {
    const QueryDescriptor query = search.from_signature(c.member(q, 900 + q));
    SearchReport report;
    const auto found = search.search(query, 5, budget, &report);
    // The reference: every one of the 30 bounded whole, the 8 smallest registered whole.
    const auto ranked = index.nearest(query.features, budget.bounds);
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t i = 0; i < ranked.size(); ++i) {
      order.emplace_back(std::max(ranked[i].bound, bound(query.signature, ranked[i].signature)), i);
    }
    std::sort(order.begin(), order.end());
    std::vector<double> reference;
    for (std::size_t i = 0; i < budget.candidates; ++i) {
      reference.push_back(c.comparer.compare(query.signature, ranked[order[i].second].signature).d);
    }
    std::sort(reference.begin(), reference.end());
    ASSERT_EQ(found.size(), 5u);
    for (std::size_t r = 0; r < found.size(); ++r) {
      if (report.exact) {
        EXPECT_LE(found[r].d, reference[r] * (1 + 1e-12)) << "query " << q << " rank " << r;
      } else {
        EXPECT_DOUBLE_EQ(found[r].d, reference[r]) << "query " << q << " rank " << r;
      }
    }
  }
}

// Budgets large enough to finish: the multi-step search returns exhaustive registration's k best,
// proves it, and registers far fewer models than there are.
TEST(SimilaritySearch, FinishedSearchIsExhaustiveRegistration) {
  const Collection c;
  ModelIndex index(c.comparer);
  for (unsigned cls = 0; cls < 12; ++cls) {
    for (unsigned m = 0; m < 8; ++m) {
      index.insert(
          {named("c", cls) + named("m", m), named("class ", cls), c.member(cls, cls * 10 + m)});
    }
  }
  const SimilaritySearch search(c.comparer, SearchBudget{}, index);
  constexpr auto unlimited = std::numeric_limits<std::size_t>::max();
  std::size_t registered = 0;
  for (unsigned q = 0; q < 6; ++q) {
    const QueryDescriptor query = search.from_signature(c.member(q * 2, 500 + q));
    const auto reference = search.search(query, 10, true);
    SearchReport report;
    const auto found = search.search(query, 10, SearchBudget{unlimited, unlimited}, &report);
    EXPECT_TRUE(report.exact);
    ASSERT_EQ(found.size(), reference.size());
    for (std::size_t i = 0; i < found.size(); ++i) {
      EXPECT_EQ(found[i].id, reference[i].id) << "query " << q << " rank " << i;
      EXPECT_DOUBLE_EQ(found[i].d, reference[i].d);
      EXPECT_EQ(found[i].name, reference[i].name);
    }
    registered += report.registered;
  }
  EXPECT_LT(registered, 6u * 96 / 2) << "the bounds should spare most registrations";
}

// With step 3a the estimates choose what is registered: the answer is the k best D of the
// `candidates` best estimated among the bounded, registered whole (each d the registration's),
// within the budgets; proven exact only when it is exhaustive registration's.
TEST(SimilaritySearch, EstimatesChooseWhatIsRegistered) {
  const Collection c;
  const LowBandBound bound(c.comparer);
  ModelIndex index(c.comparer);
  insert_eighty(c, index);
  const SearchBudget budget{6, 30, 0, 30};
  const SimilaritySearch search(c.comparer, budget, index);
  std::size_t proven = 0;
  for (const unsigned q : {0u, 2u, 5u, 6u, 7u}) {
    const QueryDescriptor query = search.from_signature(c.member(q, 950 + q));
    SearchReport report;
    const auto found = search.search(query, 5, budget, &report);
    EXPECT_LE(report.refined, budget.refined);
    EXPECT_LE(report.registered, budget.candidates);
    EXPECT_GE(report.refined, report.registered);  // (fewer once the best estimates are proven)
    // The reference: every one of the 30 bounded whole and estimated whole, the 6 best estimated
    // registered.
    const auto ranked = index.nearest(query.features, budget.bounds);
    std::vector<std::pair<double, std::size_t>> estimates;
    for (std::size_t i = 0; i < ranked.size(); ++i) {
      LowBandBound::Detail detail;
      bound(bound.prepare(query.signature), ranked[i].signature,
            std::numeric_limits<double>::infinity(), &detail);
      const auto r = c.comparer.refine_unless(query.signature, ranked[i].signature, detail.starts,
                                              std::numeric_limits<double>::infinity(), {});
      estimates.emplace_back(*r, i);
    }
    std::sort(estimates.begin(), estimates.end());
    std::vector<double> reference;
    for (std::size_t i = 0; i < budget.candidates; ++i) {
      reference.push_back(
          c.comparer.compare(query.signature, ranked[estimates[i].second].signature).d);
    }
    std::sort(reference.begin(), reference.end());
    ASSERT_EQ(found.size(), 5u);
    for (std::size_t r = 0; r < found.size(); ++r) {
      EXPECT_DOUBLE_EQ(found[r].d, reference[r]) << "query " << q << " rank " << r;
      const auto model = index.find(found[r].id);
      ASSERT_TRUE(model);
      EXPECT_DOUBLE_EQ(found[r].d, c.comparer.compare(query.signature, model->signature).d);
    }
    // Proven given the bounds: a model left out is worse, or bounded at least as far.
    proven += report.exact;
    if (report.exact) {
      for (unsigned m = 0; m < 80; ++m) {
        const auto model = index.find(named("m", m));
        const auto in = [&](const Match& f) { return f.id == model->id; };
        if (std::any_of(found.begin(), found.end(), in)) continue;
        const auto features = c.comparer.features(model->signature);
        const double by_features = block_distance(query.features.data(), features.data(),
                                                  features.size(), c.comparer.feature_block());
        const double d = c.comparer.compare(query.signature, model->signature).d;
        const double bounded = std::max(by_features, bound(query.signature, model->signature));
        // (the index scans binary16 features)
        EXPECT_TRUE(d >= found.back().d || bounded >= found.back().d * (1 - 1e-3)) << model->id;
      }
    }
  }
  EXPECT_GE(proven, 1u) << "some answers should be proven";
}

TEST(SimilaritySearch, BudgetCapsTheWorkAndStoredModelsFindThemselves) {
  const Collection c;
  ModelIndex index(c.comparer, CoefficientPrecision::half);
  for (unsigned i = 0; i < 60; ++i) {
    index.insert({named("m", i), "n", c.member(i % 6, i)});
  }
  const SimilaritySearch search(c.comparer, SearchBudget{12, 24}, index);
  const auto query = search.stored("m13");
  ASSERT_TRUE(query);
  EXPECT_FALSE(search.stored("nothing"));
  SearchReport report;
  const auto found = search.search(*query, 5, search.budget(), &report);
  ASSERT_EQ(found.size(), 5u);
  EXPECT_EQ(found.front().id, "m13");
  EXPECT_EQ(found.front().d, 0.0);
  EXPECT_LE(report.registered, 12u);
  EXPECT_LE(report.bounded, 24u);
  for (std::size_t i = 1; i < found.size(); ++i) EXPECT_LE(found[i - 1].d, found[i].d);
  // More results than the budget registers: the budget grows to k.
  EXPECT_EQ(search.search(*query, 30, search.budget(), &report).size(), 30u);
  EXPECT_EQ(report.registered, 30u);
  EXPECT_TRUE(search.search(*query, 0, false).empty());
}

}  // namespace
}  // namespace vp::server
