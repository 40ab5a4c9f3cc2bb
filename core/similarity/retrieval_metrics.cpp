#include "similarity/retrieval_metrics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/error.h"

namespace vp {

namespace {

constexpr std::size_t e_measure_depth = 32;

void check_shapes(const std::vector<std::vector<double>>& distances,
                  std::span<const std::string> labels) {
  if (distances.size() != labels.size()) {
    throw Error(ErrorCode::invalid_argument, "retrieval: one label per model is needed");
  }
  for (const auto& row : distances) {
    if (row.size() != labels.size()) {
      throw Error(ErrorCode::invalid_argument, "retrieval: the distance matrix must be square");
    }
  }
}

// For query q: relevance (1/0) of the other models ranked by increasing distance (ties by index,
// so the order is deterministic).
std::vector<int> ranked_relevance(const std::vector<std::vector<double>>& distances,
                                  std::span<const std::string> labels, std::size_t q) {
  std::vector<std::size_t> order;
  for (std::size_t j = 0; j < labels.size(); ++j) {
    if (j != q) order.push_back(j);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return distances[q][a] < distances[q][b]; });
  std::vector<int> relevance;
  for (auto j : order) relevance.push_back(labels[j] == labels[q] ? 1 : 0);
  return relevance;
}

std::size_t relevant_count(std::span<const std::string> labels, std::size_t q) {
  return static_cast<std::size_t>(std::count(labels.begin(), labels.end(), labels[q])) - 1;
}

std::size_t hits_in_first(const std::vector<int>& relevance, std::size_t k) {
  k = std::min(k, relevance.size());
  return static_cast<std::size_t>(
      std::accumulate(relevance.begin(), relevance.begin() + static_cast<std::ptrdiff_t>(k), 0));
}

}  // namespace

RetrievalScores retrieval_scores(const std::vector<std::vector<double>>& distances,
                                 std::span<const std::string> labels,
                                 std::span<const std::size_t> queries) {
  check_shapes(distances, labels);
  std::vector<std::size_t> all;
  if (queries.empty()) {
    all.resize(labels.size());
    std::iota(all.begin(), all.end(), std::size_t{0});
    queries = all;
  }
  RetrievalScores s;
  for (const std::size_t q : queries) {
    VP_CHECK(q < labels.size());
    const std::size_t relevant = relevant_count(labels, q);
    if (relevant == 0) continue;
    const std::vector<int> rel = ranked_relevance(distances, labels, q);
    const double r = static_cast<double>(relevant);
    s.nearest_neighbor += rel.front();
    s.first_tier += static_cast<double>(hits_in_first(rel, relevant)) / r;
    s.second_tier += static_cast<double>(hits_in_first(rel, 2 * relevant)) / r;
    const double hits32 = static_cast<double>(hits_in_first(rel, e_measure_depth));
    if (hits32 > 0) {
      const double precision = hits32 / static_cast<double>(std::min(e_measure_depth, rel.size()));
      const double recall = hits32 / r;
      s.e_measure += 2 / (1 / precision + 1 / recall);
    }
    // DCG_1 = G_1, DCG_i = DCG_{i-1} + G_i / log2(i); ideal: all relevant first.
    double dcg = 0, ideal = 0;
    for (std::size_t i = 0; i < rel.size(); ++i) {
      const double discount = i == 0 ? 1.0 : 1.0 / std::log2(static_cast<double>(i + 1));
      dcg += rel[i] * discount;
      if (i < relevant) ideal += discount;
    }
    s.dcg += dcg / ideal;
    ++s.queries;
  }
  if (s.queries > 0) {
    const double n = static_cast<double>(s.queries);
    s.nearest_neighbor /= n, s.first_tier /= n, s.second_tier /= n, s.e_measure /= n, s.dcg /= n;
  }
  return s;
}

double mean_score(const RetrievalScores& s) {
  return (s.nearest_neighbor + s.first_tier + s.second_tier + s.e_measure + s.dcg) / 5;
}

std::vector<PrecisionRecallPoint> precision_recall_curve(
    const std::vector<std::vector<double>>& distances, std::span<const std::string> labels,
    std::size_t levels) {
  check_shapes(distances, labels);
  if (levels == 0) throw Error(ErrorCode::invalid_argument, "precision-recall: levels must be > 0");
  std::vector<PrecisionRecallPoint> curve(levels);
  for (std::size_t k = 0; k < levels; ++k) {
    curve[k].recall = static_cast<double>(k + 1) / static_cast<double>(levels);
  }
  std::size_t queries = 0;
  for (std::size_t q = 0; q < labels.size(); ++q) {
    const std::size_t relevant = relevant_count(labels, q);
    if (relevant == 0) continue;
    const std::vector<int> rel = ranked_relevance(distances, labels, q);
    // (recall, precision) after each relevant hit, then interpolated from the right.
    std::vector<PrecisionRecallPoint> raw;
    std::size_t hits = 0;
    for (std::size_t i = 0; i < rel.size(); ++i) {
      if (rel[i] == 0) continue;
      ++hits;
      raw.push_back({static_cast<double>(hits) / static_cast<double>(relevant),
                     static_cast<double>(hits) / static_cast<double>(i + 1)});
    }
    for (std::size_t k = 0; k < levels; ++k) {
      double best = 0;
      for (const auto& p : raw) {
        if (p.recall >= curve[k].recall - 1e-12) best = std::max(best, p.precision);
      }
      curve[k].precision += best;
    }
    ++queries;
  }
  if (queries > 0) {
    for (auto& p : curve) p.precision /= static_cast<double>(queries);
  }
  return curve;
}

}  // namespace vp
