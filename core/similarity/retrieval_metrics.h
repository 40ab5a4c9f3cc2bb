#pragma once
// Retrieval scores of a distance matrix against class labels, with the definitions of the Princeton
// Shape Benchmark (Shilane et al. 2004). Each model queries all others (itself excluded); a class
// of size |C| has |C| - 1 relevant models per query; models of single-model classes are not
// queries. Scores are fractions in [0, 1], averaged over queries.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace vp {

struct RetrievalScores {
  double nearest_neighbor = 0;  ///< the closest model is of the query's class
  double first_tier = 0;        ///< recall within the first |C| - 1 results
  double second_tier = 0;       ///< recall within the first 2 (|C| - 1) results
  double e_measure = 0;         ///< 2 / (1/P + 1/R) over the first 32 results
  double dcg = 0;               ///< discounted cumulative gain, normalized by the ideal ranking
  std::size_t queries = 0;
};

/// Scores of the #M x #M distance matrix `distances` (row = query) for #M `labels`, over the
/// given query models (each still ranks every other model), or all of them when empty.
RetrievalScores retrieval_scores(const std::vector<std::vector<double>>& distances,
                                 std::span<const std::string> labels,
                                 std::span<const std::size_t> queries = {});

/// The one figure cross-validation maximizes: the mean of NN, FT, ST, E and DCG.
double mean_score(const RetrievalScores& scores);

struct PrecisionRecallPoint {
  double recall = 0;
  double precision = 0;
};

/// Precision at `levels` evenly spaced recall values (1/levels .. 1), interpolated (the highest
/// precision at any recall at least that value) and averaged over queries.
std::vector<PrecisionRecallPoint> precision_recall_curve(
    const std::vector<std::vector<double>>& distances, std::span<const std::string> labels,
    std::size_t levels = 20);

}  // namespace vp
