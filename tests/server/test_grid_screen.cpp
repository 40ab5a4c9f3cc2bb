// The grid screen: the coarse grid of C from the query's matrix equals the grid of each pair's own
// cross power, the screen is at least the low-band bound it stands in for, and a screened search
// bounds the screen's best and keeps exhaustive registration's answer when nothing is dropped.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <random>

#include "model_names.h"
#include "query/grid_screen.h"
#include "query/low_band_bound.h"
#include "query/similarity_search.h"
#include "signature_collection.h"
#include "similarity/band_invariants.h"
#include "similarity/spherical_harmonic_fit.h"

namespace vp::server {
namespace {

using vp::test::Collection;
using vp::test::named;

TEST(GridScreen, LargestGridValuesAreTheLargestProducts) {
  std::mt19937 random(5);
  std::normal_distribution<float> normal;
  for (const std::size_t terms : {std::size_t{1}, std::size_t{25}, std::size_t{50}}) {
    for (const std::size_t stride : {kGridStride, 4 * kGridStride, std::size_t{864}}) {
      std::vector<float> rows(terms * stride), b(kGridBatch * terms);
      for (float& x : rows) x = normal(random);
      for (float& x : b) x = normal(random);
      const float* each[kGridBatch];
      for (std::size_t c = 0; c < kGridBatch; ++c) each[c] = b.data() + c * terms;
      float out[kGridBatch];
      largest_grid_values(rows.data(), terms, stride, each, out);
      for (std::size_t c = 0; c < kGridBatch; ++c) {
        double expected = -std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < stride; ++j) {
          double sum = 0;
          for (std::size_t i = 0; i < terms; ++i) sum += double(rows[i * stride + j]) * each[c][i];
          expected = std::max(expected, sum);
        }
        EXPECT_NEAR(out[c], expected, 1e-5 * (1 + std::abs(expected)))
            << terms << " terms, stride " << stride << ", candidate " << c;
      }
    }
  }
}

// The screen from its definition (grid_screen.h), each pair's coarse grid made from its own cross
// power: what the query's matrix must reproduce for every candidate.
double screen_by_definition(const Comparer& comparer, const HarmonicSignature& a,
                            const HarmonicSignature& b, int low_band) {
  const SimilaritySettings& settings = comparer.settings();
  So3SearchSettings grid;
  grid.coarse_band = low_band;
  grid.coarse_angle_steps = 12;
  grid.coarse_beta_steps = 6;
  const So3Correlation correlation(low_band, grid);
  const std::size_t terms = harmonic_count(low_band);
  const double root_scale = std::sqrt(double(comparer.viewpoint_count()) / (4 * std::numbers::pi));
  CrossPower power(low_band);
  double energies = 0, high = 0, total = 0;
  auto finish = [&](const CrossPower& k) {
    std::vector<float> values;
    correlation.coarse_values(k, values);
    double best = *std::max_element(values.begin(), values.end());
    if (settings.registration.mirror) {
      correlation.coarse_values(k.mirrored(), values);
      best = std::max(best, double(*std::max_element(values.begin(), values.end())));
    }
    total += std::sqrt(std::max(0.0, energies - 2 * best) + high);
    power.clear();
    energies = high = 0;
  };
  std::vector<double> ia, ib;
  for (const SphereWeight& w : settings.weights) {
    const double f =
        (settings.shared_rotation ? std::sqrt(w.weight) : w.weight) * root_scale / w.scale;
    const auto sa = a.sphere(a.position(w.kind)), sb = b.sphere(b.position(w.kind));
    const std::vector<double> ra(sa.begin(), sa.begin() + terms),
        rb(sb.begin(), sb.begin() + terms);
    power.add(complex_coefficients(ra), complex_coefficients(rb), f * f);
    for (std::size_t i = 0; i < terms; ++i) energies += f * f * (ra[i] * ra[i] + rb[i] * rb[i]);
    band_invariants(sa, a.bands, ia);
    band_invariants(sb, b.bands, ib);
    for (std::size_t i = first_band_invariant(low_band + 1); i < ia.size(); ++i) {
      high += f * f * (ia[i] - ib[i]) * (ia[i] - ib[i]);
    }
    if (!settings.shared_rotation) finish(power);
  }
  if (settings.shared_rotation) finish(power);
  return total;
}

// A signature of the comparer's layout with random coefficients (no symmetry a member may have,
// e.g. under x -> -x, hides what mirrors do).
HarmonicSignature randomized(HarmonicSignature s, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<float> normal;
  for (float& c : s.coefficients) c = normal(random);
  return s;
}

// The screens of candidates, taken kGridBatch at a time as the index hands them over (the low
// coefficients of their spheres one candidate after the other).
std::vector<double> screens(const GridScreen& screen, const GridScreen::Query& query,
                            const Comparer& comparer, const std::vector<HarmonicSignature>& b) {
  std::vector<double> out(b.size());
  for (std::size_t first = 0; first < b.size(); first += kGridBatch) {
    const std::size_t count = std::min(kGridBatch, b.size() - first);
    std::vector<std::vector<float>> features;
    std::vector<const float*> rows;
    std::vector<float> low;
    for (std::size_t c = first; c < first + count; ++c) {
      features.push_back(comparer.features(b[c]));
      for (const SphereKind kind : screen.spheres()) {
        const auto sphere = b[c].sphere(b[c].position(kind)).first(screen.terms());
        low.insert(low.end(), sphere.begin(), sphere.end());
      }
    }
    for (const auto& f : features) rows.push_back(f.data());
    screen(query, rows, low, std::span<double>(out).subspan(first, count));
  }
  return out;
}

TEST(GridScreen, MatchesEachPairsOwnCoarseGridAndLiesAboveTheLowBandBound) {
  for (const bool shared : {false, true}) {
    for (const bool mirror : {false, true}) {
      SimilaritySettings settings;
      settings.shared_rotation = shared;
      settings.registration.mirror = mirror;
      // In kind order, as the screen's blocks (and the features') are.
      settings.weights = {{SphereKind::vmi, 0.6, 1.5}, {SphereKind::saliency, 0.4, 0.8}};
      const Collection c(settings);
      const GridScreen screen(c.comparer, 3);
      const LowBandBound bound(c.comparer, 3);
      ASSERT_EQ(screen.spheres().size(), 2u);
      ASSERT_EQ(screen.terms(), 16u);
      for (unsigned i = 0; i < 4; ++i) {
        const HarmonicSignature a = i % 2 ? c.member(i % 3, i) : randomized(c.member(0, 0), i);
        // Batches of four and a short one of three.
        std::vector<HarmonicSignature> b;
        for (unsigned j = 0; j < 7; ++j) {
          b.push_back(j % 2 ? c.member((i + j) % 4, 50 + 10 * i + j)
                            : randomized(c.member(0, 0), 90 + 10 * i + j));
        }
        const GridScreen::Query query = screen.prepare(a, c.comparer.features(a));
        const std::vector<double> values = screens(screen, query, c.comparer, b);
        for (std::size_t j = 0; j < b.size(); ++j) {
          EXPECT_NEAR(values[j], screen_by_definition(c.comparer, a, b[j], 3), 2e-4 * values[j])
              << "shared " << shared << " mirror " << mirror << " pair " << i << "/" << j;
          // The grid's maximum is at most the search's: the screen is at least the bound.
          EXPECT_GE(values[j], bound(a, b[j]) * (1 - 1e-4)) << "pair " << i << "/" << j;
        }
      }
    }
  }
}

// The index's side: the `keep` smallest by the screen of the `count` nearest by features, smallest
// first, with what the features say of every model not kept; coefficients handed over as held.
TEST(GridScreen, IndexKeepsTheSmallestScreened) {
  const Collection c{SimilaritySettings{}};
  for (const CoefficientPrecision precision :
       {CoefficientPrecision::float32, CoefficientPrecision::half}) {
    ModelIndex index(c.comparer, precision);
    std::vector<HarmonicSignature> held;
    for (unsigned i = 0; i < 40; ++i) {
      held.push_back(index.as_held(c.member(i % 5, 11 * i)));
      index.insert({named("m", i), "n", held.back()});
    }
    // A screen by the first coefficient of the VMI sphere's band 1, seen through the batches.
    const std::size_t vmi = held[0].position(SphereKind::vmi);
    const CandidateScreen screen{{SphereKind::vmi},
                                 2,
                                 3,
                                 [](std::span<const float* const> rows, std::span<const float> low,
                                    std::span<double> values) {
                                   ASSERT_EQ(low.size(), 2 * rows.size());
                                   for (std::size_t m = 0; m < rows.size(); ++m)
                                     values[m] = low[2 * m + 1];
                                 }};
    const QueryDescriptor query{held[7], c.comparer.features(held[7])};
    const auto nearest = index.nearest(query.features, 30);
    const ScreenedCandidates found = index.screened(query.features, 30, 10, screen);
    std::vector<std::pair<float, std::string>> expected;
    for (const Candidate& m : nearest) {
      expected.emplace_back(m.signature.sphere(vmi)[1], m.id);
    }
    std::stable_sort(expected.begin(), expected.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    ASSERT_EQ(found.kept.size(), 10u);
    double rest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < expected.size(); ++i) {
      if (i < 10) {
        EXPECT_EQ(found.kept[i].id, expected[i].second) << "rank " << i;
        continue;
      }
      for (const Candidate& m : nearest) {
        if (m.id == expected[i].second) rest = std::min(rest, m.bound);
      }
    }
    EXPECT_DOUBLE_EQ(found.rest, std::min(rest, nearest.back().bound));
    for (const Candidate& m : found.kept) {
      const auto& h = held[std::stoul(m.id.substr(1))];
      EXPECT_EQ(m.signature.coefficients, h.coefficients);
    }
    // No more than `keep`: all of them, nearest by features first, none screened out.
    const ScreenedCandidates all = index.screened(query.features, 40, 40, screen);
    ASSERT_EQ(all.kept.size(), 40u);
    EXPECT_EQ(all.rest, std::numeric_limits<double>::infinity());
    for (std::size_t i = 1; i < all.kept.size(); ++i) {
      EXPECT_LE(all.kept[i - 1].bound, all.kept[i].bound);
    }
  }
}

// The screened search: the `bounds` best screened of the feature neighbours are bounded, and
// with every model kept it is the unscreened search; a search that dropped models proves nothing
// it cannot.
TEST(GridScreen, ScreenedSearchBoundsTheScreensBest) {
  const Collection c{SimilaritySettings{}};
  ModelIndex index(c.comparer);
  for (unsigned i = 0; i < 120; ++i) index.insert({named("m", i), "n", c.member(i % 12, 7 * i)});
  const SimilaritySearch search(c.comparer, SearchBudget{}, index);
  const GridScreen screen(c.comparer);
  constexpr auto unlimited = std::numeric_limits<std::size_t>::max();
  for (unsigned q = 0; q < 5; ++q) {
    const QueryDescriptor query = search.from_signature(c.member(q, 700 + q));
    // With 16 bounded of 120 screened, what is bounded is the screen's 16 best.
    SearchReport report;
    const auto found = search.search(query, 5, SearchBudget{16, 16, 120, 0}, &report);
    EXPECT_EQ(report.screened, 120u);
    EXPECT_LE(report.bounded, 16u);
    const GridScreen::Query prepared = screen.prepare(query.signature, query.features);
    const auto all = index.nearest(query.features, index.size());
    std::vector<HarmonicSignature> signatures;
    for (const Candidate& m : all) signatures.push_back(m.signature);
    const std::vector<double> values = screens(screen, prepared, c.comparer, signatures);
    std::vector<std::pair<double, std::string>> by_screen;
    for (std::size_t i = 0; i < all.size(); ++i) by_screen.emplace_back(values[i], all[i].id);
    std::sort(by_screen.begin(), by_screen.end());
    std::vector<std::string> best16;
    for (std::size_t i = 0; i < 16; ++i) best16.push_back(by_screen[i].second);
    ASSERT_EQ(found.size(), 5u);
    for (const Match& m : found) {
      EXPECT_NE(std::find(best16.begin(), best16.end(), m.id), best16.end())
          << "query " << q << ": " << m.id << " was not among the screen's best";
    }
    const auto exhaustive = search.search(query, 5, true);
    if (report.exact) {  // proven only if it is so
      for (std::size_t r = 0; r < 5; ++r) EXPECT_EQ(found[r].id, exhaustive[r].id);
    }
    // Screening every model into the bounds changes nothing.
    SearchReport plain_report, kept_report;
    const auto plain = search.search(query, 5, SearchBudget{8, 120, 0, 0}, &plain_report);
    const auto kept = search.search(query, 5, SearchBudget{8, 120, 120, 0}, &kept_report);
    EXPECT_EQ(kept_report.screened, 0u);
    ASSERT_EQ(plain.size(), kept.size());
    for (std::size_t r = 0; r < plain.size(); ++r) EXPECT_EQ(plain[r].id, kept[r].id);
    EXPECT_EQ(plain_report.exact, kept_report.exact);
    // No budget: exhaustive, screen or none.
    SearchReport unlimited_report;
    const auto full =
        search.search(query, 5, SearchBudget{unlimited, unlimited, unlimited}, &unlimited_report);
    EXPECT_TRUE(unlimited_report.exact);
    for (std::size_t r = 0; r < 5; ++r) EXPECT_EQ(full[r].id, exhaustive[r].id);
  }
}

}  // namespace
}  // namespace vp::server
