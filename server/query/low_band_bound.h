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
#include <memory>
#include <vector>

#include "similarity/dissimilarity.h"
#include "similarity/so3_correlation.h"

namespace vp::server {

class LowBandBound {
 public:
  /// The bound for the SO(3) search of `comparer`, registering bands 0..low_band (capped by the
  /// comparer's bands) on a grid of `angle_steps` x `beta_steps` x `angle_steps`.
  LowBandBound(const Comparer& comparer, int low_band = 4, int angle_steps = 12,
               int beta_steps = 6);

  int low_band() const { return low_band_; }

  /// A lower bound of comparer.compare(a, b).d (signatures of the comparer).
  double operator()(const HarmonicSignature& a, const HarmonicSignature& b) const;

 private:
  struct Sphere {
    SphereKind kind;
    double weight;  // w_s / scale_s^2 (shared rotation) or w_s / scale_s (each its own)
  };

  std::vector<Sphere> spheres_;
  bool shared_rotation_ = true;
  bool mirror_ = false;
  double scale_ = 1;  // N / 4 pi
  int low_band_ = 0;
  std::shared_ptr<const So3Correlation> search_;
};

}  // namespace vp::server
