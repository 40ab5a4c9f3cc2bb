#include "similarity/cross_validation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <set>

#include "common/error.h"

namespace vp {

namespace {

std::vector<std::size_t> queries_where(std::span<const int> fold_of, int fold, bool in) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < fold_of.size(); ++i) {
    if ((fold_of[i] == fold) == in) out.push_back(i);
  }
  return out;
}

int fold_count(std::span<const int> fold_of) {
  return fold_of.empty() ? 0 : *std::max_element(fold_of.begin(), fold_of.end()) + 1;
}

// Mean and population standard deviation of the folds' test scores.
void summarize(CrossValidation& cv) {
  const double k = static_cast<double>(cv.folds.size());
  auto fields = [](RetrievalScores& s) {
    return std::array<double*, 5>{&s.nearest_neighbor, &s.first_tier, &s.second_tier, &s.e_measure,
                                  &s.dcg};
  };
  for (auto& f : cv.folds) {
    auto m = fields(cv.mean);
    auto t = fields(f.test);
    for (std::size_t i = 0; i < 5; ++i) *m[i] += *t[i] / k;
    cv.mean.queries += f.test.queries;
  }
  for (auto& f : cv.folds) {
    auto m = fields(cv.mean);
    auto sp = fields(cv.spread);
    auto t = fields(f.test);
    for (std::size_t i = 0; i < 5; ++i) *sp[i] += (*t[i] - *m[i]) * (*t[i] - *m[i]) / k;
  }
  for (double* v : fields(cv.spread)) *v = std::sqrt(*v);
}

}  // namespace

std::vector<int> assign_folds(std::span<const std::string> labels, int folds, FoldBy by,
                              unsigned seed) {
  if (folds < 2) throw Error(ErrorCode::invalid_argument, "cross-validation needs >= 2 folds");
  std::mt19937 rng(seed);
  std::vector<int> fold_of(labels.size(), 0);
  std::map<std::string, std::vector<std::size_t>> by_label;
  for (std::size_t i = 0; i < labels.size(); ++i) by_label[labels[i]].push_back(i);
  if (by == FoldBy::label) {
    if (by_label.size() < static_cast<std::size_t>(folds)) {
      throw Error(ErrorCode::invalid_argument, "fewer classes than folds");
    }
    std::vector<const std::vector<std::size_t>*> classes;
    for (const auto& [label, members] : by_label) classes.push_back(&members);
    std::shuffle(classes.begin(), classes.end(), rng);
    for (std::size_t c = 0; c < classes.size(); ++c) {
      for (auto i : *classes[c]) fold_of[i] = static_cast<int>(c % static_cast<std::size_t>(folds));
    }
    return fold_of;
  }
  if (labels.size() < static_cast<std::size_t>(folds)) {
    throw Error(ErrorCode::invalid_argument, "fewer models than folds");
  }
  // Round robin over the classes' shuffled members, continuing where the last class stopped, so
  // folds stay balanced in size and each class is spread.
  std::size_t next = 0;
  for (auto& [label, members] : by_label) {
    std::shuffle(members.begin(), members.end(), rng);
    for (auto i : members) fold_of[i] = static_cast<int>(next++ % static_cast<std::size_t>(folds));
  }
  return fold_of;
}

std::vector<std::vector<SphereWeight>> weight_grid(std::span<const SphereKind> kinds, double step) {
  if (kinds.empty() || !(step > 0 && step <= 1)) {
    throw Error(ErrorCode::invalid_argument, "weight grid needs spheres and a step in (0, 1]");
  }
  const int units = static_cast<int>(std::lround(1 / step));
  if (std::abs(units * step - 1) > 1e-9) {
    throw Error(ErrorCode::invalid_argument, "the weight step must divide 1");
  }
  std::vector<std::vector<SphereWeight>> out;
  std::vector<int> counts(kinds.size(), 0);
  // Every composition of `units` into kinds.size() non-negative parts.
  auto recurse = [&](auto&& self, std::size_t at, int left) -> void {
    if (at + 1 == kinds.size()) {
      counts[at] = left;
      std::vector<SphereWeight> w;
      for (std::size_t i = 0; i < kinds.size(); ++i) {
        w.push_back({kinds[i], counts[i] * step, 1});
      }
      out.push_back(std::move(w));
      return;
    }
    for (int c = left; c >= 0; --c) {
      counts[at] = c;
      self(self, at + 1, left - c);
    }
  };
  recurse(recurse, 0, units);
  std::stable_partition(out.begin(), out.end(), [](const std::vector<SphereWeight>& w) {
    return std::count_if(w.begin(), w.end(), [](const SphereWeight& x) { return x.weight > 0; }) ==
           1;
  });
  return out;
}

CrossValidation cross_validate(std::span<const DistanceMatrix> candidates,
                               std::span<const std::string> labels, std::span<const int> fold_of) {
  if (candidates.empty()) throw Error(ErrorCode::invalid_argument, "no candidates to choose from");
  VP_CHECK(fold_of.size() == labels.size());
  CrossValidation cv;
  for (int fold = 0; fold < fold_count(fold_of); ++fold) {
    const auto training = queries_where(fold_of, fold, false);
    const auto test = queries_where(fold_of, fold, true);
    FoldResult result;
    double best = -1;
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      const double score = mean_score(retrieval_scores(candidates[c], labels, training));
      if (score > best) best = score, result.chosen = c;
    }
    result.test = retrieval_scores(candidates[result.chosen], labels, test);
    cv.folds.push_back(result);
  }
  summarize(cv);
  return cv;
}

CrossValidation fold_scores(const DistanceMatrix& distances, std::span<const std::string> labels,
                            std::span<const int> fold_of) {
  return cross_validate(std::span(&distances, 1), labels, fold_of);
}

}  // namespace vp
