#pragma once
// Choosing a descriptor's settings (spheres and weights) by cross-validation on labelled models:
// the models are split into K folds; for each fold, the candidate that scores best on the queries
// of the other folds is chosen and scored on the queries of that fold, which took no part in the
// choice. Every query still ranks the whole collection.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "similarity/dissimilarity.h"
#include "similarity/retrieval_metrics.h"

namespace vp {

enum class FoldBy {
  model,  ///< stratified: each class's models spread over the folds
  label,  ///< whole classes per fold: the held-out queries are of classes never tuned on
};

/// The fold (0..folds-1) of each model, from a seeded shuffle. Throws invalid_argument when there
/// are fewer classes (label) or models (model) than folds.
std::vector<int> assign_folds(std::span<const std::string> labels, int folds, FoldBy by,
                              unsigned seed = 1);

/// Every weighting of `kinds` on the simplex grid of `step` (weights multiples of step, summing
/// to 1), the single spheres first.
std::vector<std::vector<SphereWeight>> weight_grid(std::span<const SphereKind> kinds, double step);

struct FoldResult {
  std::size_t chosen = 0;  ///< index of the candidate chosen on the other folds
  RetrievalScores test;    ///< its scores on this fold's queries
};

struct CrossValidation {
  std::vector<FoldResult> folds;
  RetrievalScores mean, spread;  ///< over folds: mean and (population) standard deviation
};

/// Cross-validates the choice among candidate distance matrices (#M x #M each).
CrossValidation cross_validate(std::span<const DistanceMatrix> candidates,
                               std::span<const std::string> labels, std::span<const int> fold_of);

/// Mean and spread over folds of one fixed matrix's scores (a single sphere: nothing to choose).
CrossValidation fold_scores(const DistanceMatrix& distances, std::span<const std::string> labels,
                            std::span<const int> fold_of);

}  // namespace vp
