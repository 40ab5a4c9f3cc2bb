#pragma once
// Answering "which stored models look like this one?" from memory alone (ModelIndex: no store, no
// store lock), by a multi-step search on bounds of D (Seidl and Kriegel, "Optimal multi-step
// k-nearest neighbor search", SIGMOD 1998):
//   1. the `bounds` nearest models by their features (band norms: a lower bound of D, FLANN),
//      or, with `screened` larger, the `screened` nearest by features and of those the `bounds`
//      best by the coarse grid of their low bands (query/grid_screen.h: a tenth of a bound each);
//   2. for those, the low-band bound (query/low_band_bound.h: ~0.9 D, a twelfth of the cost);
//   3. registration over SO(3) on the whole signature (thesis 7.2 generalized) in order of that
//      bound, until the k-th best D is at most the next bound (then no model left can enter the k
//      best: exact) or `candidates` models are registered (near exact);
//   or, with `refined` larger than `candidates`: 3a. in order of the bound, up to `refined`
//      models registered by Newton's method alone from their low bands' best rotations
//      (Comparer::refine_unless: no grid, a fraction of a registration), until the
//      `candidates`-th best of those estimates is at most the next bound; 3b. the `candidates`
//      best estimated registered on the grid, and the k best of those returned.
// `exhaustive` registers every model instead (the reference the prefilter is measured against).
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "index/model_index.h"
#include "query/grid_screen.h"
#include "query/low_band_bound.h"
#include "similarity/dissimilarity.h"

namespace vp::server {

struct Match {
  std::string id;
  std::string name;
  double d = 0;
  double d_vmi = 0;
  double d_saliency = 0;
  Matrix3 rotation;  ///< turns the match onto the query (the match's sphere at R^T x lands on x)
};

struct QueryDescriptor {
  HarmonicSignature signature;  ///< what registration compares
  std::vector<float> features;  ///< prefilter features (lower bounds of D)
};

/// How much of the multi-step search a query may do; SIZE_MAX in both: until exact.
struct SearchBudget {
  std::size_t candidates = 80;  ///< most models registered on all bands (at least k)
  std::size_t bounds = 1024;    ///< most models given the low-band bound (at least candidates)
  /// Feature neighbours screened for those bounds (query/grid_screen.h); at most `bounds`: none.
  std::size_t screened = 16384;
  /// Models registered from their low bands' rotations to choose the `candidates` registered on
  /// the grid (step 3a), at most `bounds`; at most `candidates`: none (each bounded model goes to
  /// the grid).
  std::size_t refined = 1024;
};

/// What a query did (for figures and tests).
struct SearchReport {
  std::size_t screened = 0;        ///< models screened by the coarse grid
  std::size_t bounded = 0;         ///< low-band bounds computed
  std::size_t bound_searches = 0;  ///< their small SO(3) searches (per sphere, some cut short)
  std::size_t refined = 0;         ///< registrations from the low bands' rotations (step 3a)
  std::size_t registered = 0;      ///< full registrations
  bool exact = false;              ///< the k best are provably the k best (given the bounds)
  /// Wall time of each step: the features' nearest and their screens (1), the low-band bounds
  /// (2), the scores in bound order (3, or 3a's estimates), the registration of the best
  /// estimated (3b).
  struct Seconds {
    double screen = 0, bounds = 0, scores = 0, registration = 0;
  } seconds;
};

class SimilaritySearch {
 public:
  SimilaritySearch(const Comparer& comparer, SearchBudget budget, ModelIndex& index);

  /// The k best matches, best first, within the default budget (or all models, exhaustive).
  std::vector<Match> search(const QueryDescriptor& query, std::size_t k, bool exhaustive) const;
  /// The same within `budget`.
  std::vector<Match> search(const QueryDescriptor& query, std::size_t k, SearchBudget budget,
                            SearchReport* report = nullptr) const;

  /// A stored model's query form (from the index); nullopt if it is not indexed (yet).
  std::optional<QueryDescriptor> stored(const std::string& id) const;
  /// The query form of a signature made by this search's comparer.
  QueryDescriptor from_signature(HarmonicSignature signature) const;

  const Comparer& comparer() const { return comparer_; }
  const SearchBudget& budget() const { return budget_; }

 private:
  std::vector<Match> register_all(const QueryDescriptor& query, std::size_t k) const;
  std::pair<std::vector<Candidate>, double> first_step(const QueryDescriptor& query,
                                                       std::size_t bounds, std::size_t screened,
                                                       SearchReport& done) const;

  Comparer comparer_;
  LowBandBound low_band_bound_;
  GridScreen grid_screen_;
  SearchBudget budget_;
  ModelIndex& index_;
};

}  // namespace vp::server
