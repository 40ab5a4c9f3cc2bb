// The in-memory index on real labelled shapes (../shared/data/furniture and any other set given):
// what half-precision coefficients do to retrieval scores (NN, FT, ST, E, DCG, against float32);
// how tight the prefilter's two lower bounds are (the features' band norms, the low-band bound),
// what recall@10 against exhaustive registration registering K models in the order of each reaches
// and how many registrations its exact stopping rule needs; the server's own search at its default
// budget against exhaustive registration; and how far apart same-class descriptors are (what
// bench_server's synthetic descriptors are made to match). Usage: bench_index [--weights W]
// [DIR [CACHE]]... (DIR holds labels.tsv, relpath and class columns; descriptors at the defaults,
// cached in the descriptor cache file CACHE when given). With --synthetic N (N > 1000), on N
// synthetic models instead: how much of the exact 10 best the first M by features and by the
// low-band bound hold; with --graph LINKS BREADTH as well, what a graph on the bound reaches; with
// --budgets instead, recall@10 and time of several search budgets side by side (those given by
// --budget C/B/S/R, repeated, if any: registered, bounded, screened, refined); with --losses
// instead, which step of the default budget drops each of the exact 10 best. --answers FILE keeps
// the exact answers of the synthetic queries in FILE for the next run.
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include <array>
#include <limits>
#include "bench_support.h"
#include "bound_graph.h"
#include "collection_figures.h"
#include "index/feature_distance.h"
#include "index/model_index.h"
#include "query/best_matches.h"
#include "query/grid_screen.h"
#include "query/low_band_bound.h"
#include "query/similarity_search.h"
#include "similarity/dissimilarity.h"
#include "similarity/retrieval_metrics.h"
#include "similarity/sphere_weights.h"
#include "synthetic_collection.h"

namespace {

using namespace vp;
using bench::Matrix;

// The prefilter's distance of two feature rows of blocks of `block` (Comparer::feature_block).
double feature_distance(const std::vector<float>& a, const std::vector<float>& b,
                        std::size_t block) {
  return server::block_distance(a.data(), b.data(), a.size(), block);
}

void print_scores(const char* what, const RetrievalScores& s) {
  std::printf("  %-22s NN %5.1f  FT %5.1f  ST %5.1f  E %5.1f  DCG %5.1f\n", what,
              100 * s.nearest_neighbor, 100 * s.first_tier, 100 * s.second_tier, 100 * s.e_measure,
              100 * s.dcg);
}

double largest_score_change(const RetrievalScores& a, const RetrievalScores& b) {
  return 100 *
         std::max({std::abs(a.nearest_neighbor - b.nearest_neighbor),
                   std::abs(a.first_tier - b.first_tier), std::abs(a.second_tier - b.second_tier),
                   std::abs(a.e_measure - b.e_measure), std::abs(a.dcg - b.dcg)});
}

// Every model queries the whole set (itself included, as a stored model queries the server).
void prefilter_figures(const Matrix& d, const Matrix& bound, std::size_t k) {
  const std::size_t m = d.size();
  std::vector<std::size_t> budgets{10, 20, 30, 50, 100};
  std::vector<double> recall(budgets.size(), 0.0);
  std::vector<double> needed;
  for (std::size_t q = 0; q < m; ++q) {
    std::vector<std::size_t> truth(m);
    std::iota(truth.begin(), truth.end(), 0);
    std::sort(truth.begin(), truth.end(), [&](std::size_t a, std::size_t b) {
      return d[q][a] != d[q][b] ? d[q][a] < d[q][b] : a < b;
    });
    truth.resize(std::min(k, m));
    std::vector<std::size_t> order(m);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return bound[q][a] != bound[q][b] ? bound[q][a] < bound[q][b] : a < b;
    });
    for (std::size_t b = 0; b < budgets.size(); ++b) {
      std::vector<std::size_t> taken(order.begin(),
                                     order.begin() + std::min(m, std::max(budgets[b], k)));
      std::sort(taken.begin(), taken.end(), [&](std::size_t x, std::size_t y) {
        return d[q][x] != d[q][y] ? d[q][x] < d[q][y] : x < y;
      });
      taken.resize(std::min(k, taken.size()));
      std::size_t hits = 0;
      for (std::size_t t : taken) hits += std::count(truth.begin(), truth.end(), t);
      recall[b] += double(hits) / double(truth.size());
    }
    // The exact rule: register in bound order until the k-th best D is at most the next bound.
    server::BestMatches<std::size_t> top(k);
    std::size_t registered = 0;
    for (std::size_t i = 0; i < m; ++i) {
      if (top.proves_exact(bound[q][order[i]])) break;
      top.offer(order[i], d[q][order[i]]);
      ++registered;
    }
    needed.push_back(double(registered));
  }
  std::printf("    registering K in its order, recall@%zu at K =", k);
  for (std::size_t budget : budgets) std::printf(" %zu", budget);
  std::printf(":");
  for (double r : recall) std::printf(" %.3f", r / double(m));
  std::printf(
      "\n    its exact stopping rule registers per query median %.0f, p90 %.0f, max %.0f (of "
      "%zu)\n",
      bench::percentile(needed, 0.5), bench::percentile(needed, 0.9),
      *std::max_element(needed.begin(), needed.end()), m);
}

// A bound's figures over every ordered pair: how often it exceeds D, and its mean share of D.
void bound_figures(const char* what, const Matrix& d, const Matrix& bound) {
  std::size_t above = 0, pairs = 0;
  double share = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    for (std::size_t j = 0; j < d.size(); ++j) {
      if (i == j) continue;
      ++pairs;
      if (bound[i][j] > d[i][j] * (1 + 1e-4) + 1e-6) ++above;
      share += d[i][j] > 0 ? bound[i][j] / d[i][j] : 1.0;
    }
  }
  std::printf("  %s: %.3f of D on average, above D in %zu of %zu pairs\n", what,
              share / static_cast<double>(pairs), above, pairs);
}

// Every signature into `index`, model i as id and name "i".
void insert_numbered(server::ModelIndex& index, const std::vector<HarmonicSignature>& full) {
  std::vector<server::IndexedModel> models;
  for (std::size_t i = 0; i < full.size(); ++i) {
    models.push_back({std::to_string(i), std::to_string(i), full[i]});
  }
  index.insert(std::move(models));
}

// The server's own search (ModelIndex in binary16, SimilaritySearch at its default budget) with
// every model as a query against exhaustive registration of the same index.
void server_search_figures(const Comparer& comparer, const std::vector<HarmonicSignature>& full,
                           std::size_t k) {
  server::ModelIndex index(comparer, server::CoefficientPrecision::half);
  insert_numbered(index, full);
  const server::SearchBudget budget;
  const server::SimilaritySearch search(comparer, budget, index);
  double recall = 0, registered = 0, bounded = 0, searches = 0, exact = 0;
  for (std::size_t q = 0; q < full.size(); ++q) {
    const auto query = search.stored(std::to_string(q));
    const auto truth = search.search(*query, k, true);
    server::SearchReport report;
    const auto found = search.search(*query, k, budget, &report);
    std::size_t hits = 0;
    for (const auto& m : found) {
      for (const auto& t : truth) hits += m.id == t.id;
    }
    recall += static_cast<double>(hits) / static_cast<double>(truth.size());
    registered += static_cast<double>(report.registered);
    bounded += static_cast<double>(report.bounded);
    searches += static_cast<double>(report.bound_searches);
    exact += report.exact;
  }
  const double n = static_cast<double>(full.size());
  std::printf(
      "  server search (K=%zu registrations, M=%zu bounds): recall@%zu %.3f against exhaustive; "
      "per query %.1f registered, %.1f bounded (%.2f sphere searches per bound); proven exact "
      "%.0f %%\n",
      budget.candidates, budget.bounds, k, recall / n, registered / n, bounded / n,
      searches / std::max(bounded, 1.0), 100 * exact / n);
}

// The features' order at scale: for each query, the share of the exact 10 best (the multi-step
// search without a budget) among the first M models by features (what the search bounds next).
// The stored model that is query q of a figure (spread over the collection).
// (--queries-from S shifts them all by S: another set of queries, e.g. to score on queries other
// than those a budget was chosen on.)
std::size_t queries_from = 0;
std::size_t query_model(std::size_t q, std::size_t models) {
  return (q * 7919 + queries_from) % models;
}

// The exact 10 best of each of `queries` stored models (the multi-step search without a budget
// on an index of every model in float32), by model number.
// Where exact_answers keeps them between runs (--answers FILE), empty: made each run.
std::filesystem::path answers_file;

std::vector<std::vector<std::size_t>> exact_answers(const Comparer& comparer,
                                                    const std::vector<HarmonicSignature>& full,
                                                    std::size_t queries) {
  // The file: models, queries, the first query's shift, then each answer, its size first.
  if (!answers_file.empty() && std::filesystem::exists(answers_file)) {
    std::ifstream in(answers_file);
    std::size_t models = 0, count = 0, from = 0;
    in >> models >> count >> from;
    if (models == full.size() && count == queries && from == queries_from) {
      std::vector<std::vector<std::size_t>> answers(queries);
      for (auto& answer : answers) {
        std::size_t size = 0;
        in >> size;
        answer.resize(size);
        for (auto& model : answer) in >> model;
      }
      if (in) return answers;
    }
    std::printf("bench_index: %s holds other answers, made again\n", answers_file.c_str());
  }
  server::ModelIndex index(comparer, server::CoefficientPrecision::float32);
  insert_numbered(index, full);
  const server::SimilaritySearch search(comparer, server::SearchBudget{}, index);
  constexpr auto unlimited = std::numeric_limits<std::size_t>::max();
  std::vector<std::vector<std::size_t>> answers;
  for (std::size_t q = 0; q < queries; ++q) {
    const auto query = search.stored(std::to_string(query_model(q, full.size())));
    answers.emplace_back();
    for (const auto& m : search.search(*query, 10, server::SearchBudget{unlimited, unlimited})) {
      answers.back().push_back(std::stoul(m.id));
    }
  }
  if (!answers_file.empty()) {
    std::ofstream out(answers_file);
    out << full.size() << ' ' << queries << ' ' << queries_from << '\n';
    for (const auto& answer : answers) {
      out << answer.size();
      for (const std::size_t model : answer) out << ' ' << model;
      out << '\n';
    }
  }
  return answers;
}

// Budgets side by side on one index as the server holds it (binary16): recall@10 against the
// exact 10 best and the wall time of a query on every core, the budgets taken in turn query by
// query so that each sees the machine at the same speed.
void budget_figures(const Comparer& comparer, const std::vector<HarmonicSignature>& full,
                    std::size_t queries, std::vector<server::SearchBudget> budgets) {
  const std::vector<std::vector<std::size_t>> truths = exact_answers(comparer, full, queries);
  server::ModelIndex index(comparer, server::CoefficientPrecision::half);
  insert_numbered(index, full);
  if (budgets.empty()) {
    budgets = {{64, 1024, 0, 0},        {96, 512, 8192, 0},      {32, 768, 8192, 768},
               {48, 1024, 16384, 1024}, {64, 1024, 12288, 1024}, server::SearchBudget{}};
  }
  const server::SimilaritySearch search(comparer, server::SearchBudget{}, index);
  std::vector<std::vector<double>> seconds(budgets.size());
  std::vector<double> recall(budgets.size(), 0.0), bounded(budgets.size(), 0.0),
      registered(budgets.size(), 0.0), refined(budgets.size(), 0.0);
  std::vector<std::array<double, 4>> steps(budgets.size(), std::array<double, 4>{});
  for (std::size_t q = 0; q < queries; ++q) {
    const auto query = search.stored(std::to_string(query_model(q, full.size())));
    for (std::size_t b = 0; b < budgets.size(); ++b) {
      server::SearchReport report;
      const double start = bench::now_seconds();
      const auto found = search.search(*query, 10, budgets[b], &report);
      seconds[b].push_back(bench::now_seconds() - start);
      for (const auto& m : found) {
        recall[b] += std::count(truths[q].begin(), truths[q].end(), std::stoul(m.id)) / 10.0;
      }
      bounded[b] += static_cast<double>(report.bounded);
      registered[b] += static_cast<double>(report.registered);
      refined[b] += static_cast<double>(report.refined);
      steps[b][0] += report.seconds.screen;
      steps[b][1] += report.seconds.bounds;
      steps[b][2] += report.seconds.scores;
      steps[b][3] += report.seconds.registration;
    }
  }
  const double n = static_cast<double>(queries);
  std::printf("budgets at %zu synthetic models, %zu queries, each query on every core:\n",
              full.size(), queries);
  for (std::size_t b = 0; b < budgets.size(); ++b) {
    std::printf(
        "  --prefilter %zu --prefilter-bounds %zu --prefilter-screen %zu --prefilter-refine %zu: "
        "recall@10 %.3f, p50 %.1f ms, p90 %.1f ms; %.0f bounded, %.1f refined, %.1f registered "
        "a query; mean ms in step 1 %.1f, 2 %.1f, 3 %.1f, 3b %.1f\n",
        budgets[b].candidates, budgets[b].bounds, budgets[b].screened, budgets[b].refined,
        recall[b] / n, 1e3 * bench::percentile(seconds[b], 0.5),
        1e3 * bench::percentile(seconds[b], 0.9), bounded[b] / n, refined[b] / n, registered[b] / n,
        1e3 * steps[b][0] / n, 1e3 * steps[b][1] / n, 1e3 * steps[b][2] / n, 1e3 * steps[b][3] / n);
  }
}

void candidate_figures(const Comparer& comparer, const std::vector<HarmonicSignature>& full,
                       std::size_t queries) {
  const std::vector<std::vector<std::size_t>> truths = exact_answers(comparer, full, queries);
  std::vector<std::vector<float>> features;
  for (const auto& s : full) features.push_back(comparer.features(s));
  std::vector<std::size_t> tops;
  for (std::size_t m = 100; m < full.size(); m *= 3) tops.push_back(m);
  std::vector<double> by_features(tops.size(), 0.0);
  // The low-band bound of every model at several settings (bands registered, grid): how much of
  // the exact 10 best a first step as tight as each would reach, and at what cost.
  const std::vector<std::array<int, 3>> settings = {
      {4, 12, 6}, {4, 8, 4}, {3, 8, 4}, {2, 6, 3}, {1, 2, 2}};
  std::vector<server::LowBandBound> low_bands;
  for (const auto& s : settings) low_bands.emplace_back(comparer, s[0], s[1], s[2]);
  std::vector<std::vector<double>> by_low_band(settings.size(),
                                               std::vector<double>(tops.size(), 0.0));
  std::vector<double> low_band_seconds(settings.size(), 0.0);
  for (std::size_t q = 0; q < queries; ++q) {
    const std::size_t at = query_model(q, full.size());
    const std::vector<std::size_t>& truth = truths[q];
    std::vector<double> df(full.size());
    for (std::size_t i = 0; i < full.size(); ++i)
      df[i] = feature_distance(features[at], features[i], comparer.feature_block());
    auto share = [&](const std::vector<double>& order_by, std::vector<double>& out) {
      for (std::size_t t = 0; t < tops.size(); ++t) {
        std::vector<double> sorted = order_by;
        const std::size_t m = std::min(tops[t], sorted.size());
        std::nth_element(sorted.begin(), sorted.begin() + (m - 1), sorted.end());
        const double cut = sorted[m - 1];
        std::size_t hits = 0;
        for (const std::size_t model : truth) hits += order_by[model] <= cut;
        out[t] += static_cast<double>(hits) / static_cast<double>(truth.size());
      }
    };
    share(df, by_features);
    std::vector<double> dl(full.size());
    for (std::size_t v = 0; v < low_bands.size(); ++v) {
      const server::LowBandBound::Query prepared = low_bands[v].prepare(full[at]);
      const double start = bench::now_seconds();
      tbb::parallel_for(std::size_t{0}, full.size(),
                        [&](std::size_t i) { dl[i] = low_bands[v](prepared, full[i]); });
      low_band_seconds[v] += bench::now_seconds() - start;
      share(dl, by_low_band[v]);
    }
  }
  std::printf("synthetic, %zu models: the exact 10 best among the first M by features:",
              full.size());
  for (std::size_t t = 0; t < tops.size(); ++t) {
    std::printf(" M=%zu %.3f", tops[t], by_features[t] / double(queries));
  }
  std::printf(" (%zu queries)\n", queries);
  for (std::size_t v = 0; v < settings.size(); ++v) {
    std::printf(
        "  by the low-band bound of bands 0..%d on a grid %d x %d x %d (%.1f us a bound, all "
        "cores):",
        settings[v][0], settings[v][1], settings[v][2], settings[v][1],
        1e6 * low_band_seconds[v] / double(queries) / double(full.size()));
    for (std::size_t t = 0; t < tops.size(); ++t) {
      std::printf(" M=%zu %.3f", tops[t], by_low_band[v][t] / double(queries));
    }
    std::printf("\n");
  }
}

void bench_set(const std::string& name, const std::vector<Descriptor>& descriptors,
               const std::vector<std::string>& labels, const Comparer& comparer) {
  struct {
    const std::vector<std::string>& labels;
  } set{labels};
  std::printf("%s: %zu models; comparer %s\n", name.c_str(), descriptors.size(),
              comparer.signature_key().c_str());
  const server::ModelIndex compact(comparer, server::CoefficientPrecision::half);
  std::vector<HarmonicSignature> full, half;
  std::vector<std::vector<float>> features;
  for (const auto& d : descriptors) {
    full.push_back(comparer.signature(d));
    half.push_back(compact.as_held(full.back()));
    features.push_back(comparer.features(full.back()));
  }
  for (const std::string& line : bench::band_spectrum(full)) {
    std::printf("  band energy of %s\n", line.c_str());
  }

  // Half precision against float32: retrieval scores and distances.
  double ms = 0;
  const Matrix d = bench::distance_matrix(comparer, full, &ms);
  const Matrix d_half = bench::distance_matrix(comparer, half);
  const RetrievalScores s_full = retrieval_scores(d, set.labels);
  const RetrievalScores s_half = retrieval_scores(d_half, set.labels);
  std::printf("  registration %.2f ms CPU per pair\n", ms);
  print_scores("float32 coefficients", s_full);
  print_scores("half coefficients", s_half);
  double worst_relative = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    for (std::size_t j = 0; j < d.size(); ++j) {
      if (d[i][j] > 0) {
        worst_relative = std::max(worst_relative, std::abs(d_half[i][j] / d[i][j] - 1));
      }
    }
  }
  std::printf(
      "  half against float32: largest score change %.2f points, largest relative D change "
      "%.2e\n",
      largest_score_change(s_full, s_half), worst_relative);

  // The bounds: the features' (band norms) and the low-band bounds of each tier.
  Matrix by_features(d.size(), std::vector<double>(d.size(), 0.0));
  for (std::size_t i = 0; i < d.size(); ++i) {
    for (std::size_t j = 0; j < d.size(); ++j) {
      by_features[i][j] = feature_distance(features[i], features[j], comparer.feature_block());
    }
  }
  bound_figures("features' bound (band norms)", d, by_features);
  prefilter_figures(d, by_features, 10);
  for (const int band : {2, 4}) {
    const server::LowBandBound low_band(comparer, band);
    Matrix by_low_bands = by_features;
    const double cpu = bench::process_cpu_seconds();
    for (std::size_t i = 0; i < d.size(); ++i) {
      const auto query = low_band.prepare(full[i]);
      for (std::size_t j = 0; j < d.size(); ++j) by_low_bands[i][j] = low_band(query, full[j]);
    }
    const double low_ms =
        1000 * (bench::process_cpu_seconds() - cpu) / static_cast<double>(d.size() * d.size());
    char what[96];
    std::snprintf(what, sizeof what, "low-band bound (bands 0..%d, %.4f ms per pair)",
                  low_band.low_band(), low_ms);
    bound_figures(what, d, by_low_bands);
    prefilter_figures(d, by_low_bands, 10);
  }
  server_search_figures(comparer, full, 10);
  const bench::Separation apart = bench::separation(d, set.labels);
  std::printf(
      "  separation: mean D within a class %.2f, between classes %.2f (ratio %.3f); nearest "
      "same-class D / nearest other-class D, median %.3f\n",
      apart.within, apart.between, apart.ratio(), apart.nearest);
}

// Where the default search loses the exact 10 best, at `full.size()` synthetic models: for each
// query, each of its exact 10 best is counted at the first step of the default budget that drops
// it (not among the `screened` nearest by features; screened out of the `bounds` kept; bounded
// above the `refined` smallest bounds; estimated outside the `candidates` best estimates) or as
// found, with how far its estimate is above its D when the estimate drops it.
void loss_figures(const Comparer& comparer, const std::vector<HarmonicSignature>& full,
                  std::size_t queries) {
  const std::vector<std::vector<std::size_t>> truths = exact_answers(comparer, full, queries);
  server::ModelIndex index(comparer, server::CoefficientPrecision::half);
  insert_numbered(index, full);
  const server::SearchBudget budget;
  const server::SimilaritySearch search(comparer, budget, index);
  const server::GridScreen grid(comparer);
  const server::LowBandBound bound(comparer);
  enum Stage { features, screen, bounds, estimate, found, stages };
  std::array<double, stages> lost{};
  std::vector<double> excess;  // estimate / D - 1 of those the estimate drops
  std::vector<double> screen_ranks, bound_ranks;
  for (std::size_t q = 0; q < queries; ++q) {
    const auto query = search.stored(std::to_string(query_model(q, full.size())));
    const server::GridScreen::Query prepared = grid.prepare(query->signature, query->features);
    // Every screened model but the last in screen order (keeping all of them would keep the
    // features' order).
    const server::ScreenedCandidates all = index.screened(
        query->features, budget.screened, budget.screened - 1, grid.candidate_screen(prepared));
    const std::size_t kept = std::min(budget.bounds, all.kept.size());
    std::vector<double> tight(kept), estimated(kept);
    std::vector<server::LowBandBound::Detail> detail(kept);
    const auto bound_query = bound.prepare(query->signature);
    tbb::parallel_for(std::size_t{0}, kept, [&](std::size_t i) {
      tight[i] = bound(bound_query, all.kept[i].signature, std::numeric_limits<double>::infinity(),
                       &detail[i]);
      estimated[i] = comparer
                         .refine_unless(query->signature, all.kept[i].signature, detail[i].starts,
                                        std::numeric_limits<double>::infinity(), detail[i].floors)
                         .value_or(std::numeric_limits<double>::infinity());
    });
    auto rank_of = [](const std::vector<double>& values, std::size_t i) {
      return static_cast<std::size_t>(
          std::count_if(values.begin(), values.end(), [&](double v) { return v < values[i]; }));
    };
    for (const std::size_t model : truths[q]) {
      const auto it = std::find_if(all.kept.begin(), all.kept.end(),
                                   [&](const auto& c) { return c.id == std::to_string(model); });
      if (it == all.kept.end()) {
        lost[features] += 1;
        continue;
      }
      const auto at = static_cast<std::size_t>(it - all.kept.begin());
      screen_ranks.push_back(static_cast<double>(at));
      if (at >= kept) {
        lost[screen] += 1;
        continue;
      }
      const std::size_t bound_rank = rank_of(tight, at);
      bound_ranks.push_back(static_cast<double>(bound_rank));
      if (bound_rank >= budget.refined) {
        lost[bounds] += 1;
        continue;
      }
      if (rank_of(estimated, at) >= budget.candidates) {
        lost[estimate] += 1;
        const double d = comparer.compare(query->signature, it->signature).d;
        excess.push_back(d > 0 ? estimated[at] / d - 1 : 0);
        continue;
      }
      lost[found] += 1;
    }
  }
  const double n = 10.0 * static_cast<double>(queries);
  std::printf(
      "losses of the default budget (%zu/%zu/%zu/%zu) at %zu synthetic models, %zu queries: of "
      "the exact 10 best, not among the %zu nearest by features %.3f, screened out %.3f, bounded "
      "out %.3f, estimated out %.3f, kept %.3f\n",
      budget.candidates, budget.bounds, budget.screened, budget.refined, full.size(), queries,
      budget.screened, lost[features] / n, lost[screen] / n, lost[bounds] / n, lost[estimate] / n,
      lost[found] / n);
  std::printf("  screen rank of the exact 10 best screened: median %.0f, p90 %.0f, p99 %.0f\n",
              bench::percentile(screen_ranks, 0.5), bench::percentile(screen_ranks, 0.9),
              bench::percentile(screen_ranks, 0.99));
  std::printf("  bound rank of those bounded: median %.0f, p90 %.0f, p99 %.0f\n",
              bench::percentile(bound_ranks, 0.5), bench::percentile(bound_ranks, 0.9),
              bench::percentile(bound_ranks, 0.99));
  if (!excess.empty()) {
    std::printf("  estimate above D of those it drops: median %.3f, max %.3f\n",
                bench::percentile(excess, 0.5), *std::max_element(excess.begin(), excess.end()));
  }
}

// A graph on the low-band bound (bound_graph.h) as the first step instead of the features: for
// each query, how many bounds a walk of each breadth takes and the share of the exact 10 best
// among the first 64 it finds (what the search would register) and among all it finds.
void graph_figures(const Comparer& comparer, const std::vector<HarmonicSignature>& full,
                   std::size_t queries, std::size_t links, std::size_t breadth) {
  const server::LowBandBound bound(comparer);
  bench::BoundGraph graph(bound, full, links);
  const double start = bench::now_seconds();
  graph.build(breadth);
  std::printf(
      "graph on the low-band bound, %zu synthetic models, %zu links, breadth %zu: built in "
      "%.1f s, %.0f bounds an insert\n",
      full.size(), links, breadth, bench::now_seconds() - start,
      static_cast<double>(graph.bounds()) / static_cast<double>(full.size()));
  const std::vector<std::vector<std::size_t>> truths = exact_answers(comparer, full, queries);
  for (const std::size_t walk : {64, 128, 256, 512, 1024}) {
    double first = 0, all = 0;
    graph.reset_bounds();
    for (std::size_t q = 0; q < queries; ++q) {
      const auto found = graph.search(full[query_model(q, full.size())], walk,
                                      static_cast<std::uint32_t>(977 * q + 13));
      for (const std::size_t model : truths[q]) {
        const auto it =
            std::find_if(found.begin(), found.end(),
                         [&](const bench::BoundGraph::Found& f) { return f.model == model; });
        if (it == found.end()) continue;
        all += 1;
        first += it - found.begin() < 64;
      }
    }
    const double n = 10.0 * static_cast<double>(queries);
    std::printf(
        "  walk of breadth %zu: %.0f bounds a query; the exact 10 best among its first 64 "
        "%.3f, among all %.3f (%zu queries)\n",
        walk, static_cast<double>(graph.bounds()) / static_cast<double>(queries), first / n,
        all / n, queries);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  std::vector<std::pair<std::filesystem::path, std::optional<std::filesystem::path>>> sets;
  SimilaritySettings similarity;
  std::size_t synthetic = 0, graph_links = 0, graph_breadth = 0;
  bool budgets = false, losses = false;
  std::vector<server::SearchBudget> chosen;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--synthetic" && i + 1 < argc) {
      synthetic = std::stoul(argv[++i]);
      continue;
    }
    if (std::string(argv[i]) == "--graph" && i + 2 < argc) {
      graph_links = std::stoul(argv[++i]);
      graph_breadth = std::stoul(argv[++i]);
      continue;
    }
    if (std::string(argv[i]) == "--budgets") {
      budgets = true;
      continue;
    }
    if (std::string(argv[i]) == "--budget" && i + 1 < argc) {  // C/B/S/R: the budget
      server::SearchBudget b;
      if (std::sscanf(argv[++i], "%zu/%zu/%zu/%zu", &b.candidates, &b.bounds, &b.screened,
                      &b.refined) != 4) {
        std::fprintf(stderr, "bench_index: --budget takes C/B/S/R, not %s\n", argv[i]);
        return 1;
      }
      chosen.push_back(b);
      budgets = true;
      continue;
    }
    if (std::string(argv[i]) == "--queries-from" && i + 1 < argc) {
      queries_from = std::stoul(argv[++i]);
      continue;
    }
    if (std::string(argv[i]) == "--answers" && i + 1 < argc) {
      answers_file = argv[++i];
      continue;
    }
    if (std::string(argv[i]) == "--losses") {
      losses = true;
      continue;
    }
    if (std::string(argv[i]) == "--weights" && i + 1 < argc) {
      similarity.weights = parse_sphere_weights(argv[++i]);
      continue;
    }
    std::optional<std::filesystem::path> cache;
    if (i + 1 < argc && !std::filesystem::is_directory(argv[i + 1])) cache = argv[i + 1];
    sets.emplace_back(argv[i], cache);
    if (cache) ++i;
  }
  if (sets.empty() && synthetic == 0) {
    const auto furniture = bench::shared_data("furniture");
    if (!furniture) {
      std::printf("bench_index: ../shared/data/furniture absent, skipped\n");
      return 0;
    }
    sets.emplace_back(*furniture, std::nullopt);
  }
  const ChannelSettings channel;
  const Comparer comparer(level_for_viewpoint_count(channel.viewpoints), similarity);
  if (synthetic > 0) {
    const bench::SyntheticCollection collection{bench::SyntheticSettings{}};
    std::vector<Descriptor> descriptors(synthetic);
    std::vector<std::string> labels;
    tbb::parallel_for(std::size_t{0}, synthetic, [&](std::size_t i) {
      descriptors[i] = collection.descriptor(i, comparer.compared_kinds());
    });
    for (std::size_t i = 0; i < synthetic; ++i) labels.push_back(collection.label(i));
    if (synthetic > 1000) {
      std::vector<HarmonicSignature> signatures(synthetic);
      tbb::parallel_for(std::size_t{0}, synthetic,
                        [&](std::size_t i) { signatures[i] = comparer.signature(descriptors[i]); });
      if (graph_links > 0) {
        graph_figures(comparer, signatures, 40, graph_links, graph_breadth);
      } else if (losses) {
        loss_figures(comparer, signatures, 100);
      } else if (budgets) {
        budget_figures(comparer, signatures, 100, chosen);
      } else {
        candidate_figures(comparer, signatures, 40);
      }
    } else {
      bench_set("synthetic", descriptors, labels, comparer);
    }
  }
  for (const auto& [dir, cache] : sets) {
    const bench::LabelledSet set = bench::read_labelled_set(dir);
    bench_set(set.name, bench::descriptors_of(set, channel, cache), set.labels, comparer);
  }
  return 0;
}
