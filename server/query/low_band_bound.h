#pragma once
// A tight, cheap lower bound of the comparer's D for ordering the candidates of a query.
//
// The band norms (Comparer::features) bound D from below whatever the rotation, but loosely on
// real shapes (about half of D): they let every band turn on its own. Splitting D^2 by bands,
//   D^2 = sum_l sum_s w_s (N / 4 pi) ||f_sl - D^l(R*) g_sl||^2   (shared rotation R*)
//       >= min_R [bands 0..L' at R] + sum_{l > L'} sum_s w_s (N / 4 pi) (||f_sl|| - ||g_sl||)^2,
// the low bands registered by a small SO(3) search and the norms of the bands above: a bound of
// about 0.9 D at L' = 4 for a fraction of the cost of registering all bands. (With each sphere on
// its own rotation, the same per sphere: D = sum_s w_s D_s.) The small search may miss the low
// bands' global maximum, which would make the bound too high for that pair: the search it feeds is
// near exact, not exact (bench_index counts the pairs where the bound exceeds D).
//
// The bands above L' enter by their rotation invariants (similarity/band_invariants.h: norms,
// band 2 by its tensor's eigenvalues). The query's side (low-band coefficients, invariants) is
// prepared once per query; each candidate then costs at most one small search per sphere and no
// allocation after the first.
#include <complex>
#include <limits>
#include <memory>
#include <vector>

#include "similarity/dissimilarity.h"
#include "similarity/so3_correlation.h"

namespace vp::server {

class LowBandBound {
 public:
  /// One sphere of a signature: the complex coefficients of its low bands, their energy, and the
  /// rotation invariants of every band (similarity/band_invariants.h), those of the bands above
  /// the low ones from `high_from` on.
  struct Split {
    std::vector<std::complex<double>> low;
    double low_energy = 0;
    std::vector<double> invariants;
    std::size_t high_from = 0;
  };
  /// The query's side of the bound: one split per weighted sphere.
  struct Query {
    std::vector<Split> spheres;
  };

  /// The bound for the SO(3) search of `comparer`, registering bands 0..low_band (capped by the
  /// comparer's bands) on a grid of `angle_steps` x `beta_steps` x `angle_steps`.
  LowBandBound(const Comparer& comparer, int low_band = 4, int angle_steps = 12,
               int beta_steps = 6);

  int low_band() const { return low_band_; }

  /// The query's side, for every candidate of one query.
  Query prepare(const HarmonicSignature& query) const;
  /// What a bound did, for a registration after it and for figures.
  struct Detail {
    std::size_t searches = 0;  ///< small SO(3) searches made
    SphereFloors floors{};     ///< each sphere's own bound of D_s (each on its own rotation)
    /// The low bands' best rotation of each sphere searched (every weighted sphere's, the one
    /// search's, with a shared rotation): where a registration can start (Comparer::refine_unless).
    SphereStarts starts{};
  };
  /// A lower bound of comparer.compare(query, b).d (signatures of the comparer). With each sphere
  /// on its own rotation the spheres' searches are made heaviest first and stop once the bound
  /// reaches `enough` (what is returned then is still a lower bound, at least `enough`): a
  /// candidate bounded that far can no longer matter to the search asking.
  double operator()(const Query& query, const HarmonicSignature& b,
                    double enough = std::numeric_limits<double>::infinity(),
                    Detail* detail = nullptr) const;
  double operator()(const HarmonicSignature& a, const HarmonicSignature& b) const {
    return (*this)(prepare(a), b);
  }

 private:
  struct Sphere {
    SphereKind kind;
    double weight;  // w_s / scale_s^2 (shared rotation) or w_s / scale_s (each its own)
  };
  // The largest correlation over the rotations and, with --mirror, the mirrored ones.
  std::pair<double, RotationStart> best_correlation(const CrossPower& k) const;

  std::vector<Sphere> spheres_;  // the weighted spheres, heaviest first
  bool shared_rotation_ = true;
  bool mirror_ = false;
  double scale_ = 1;  // N / 4 pi
  int low_band_ = 0;
  std::shared_ptr<const So3Correlation> search_;
};

}  // namespace vp::server
