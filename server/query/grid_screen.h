#pragma once
// A cheap second order on the features' nearest models, before the low-band bound: which of many
// feature neighbours are worth bounding.
//
// The low-band bound (query/low_band_bound.h) registers bands 0..L' of each sphere by a small
// SO(3) search: a coarse grid of C(R), then Newton from its best local maxima. C is linear in the
// candidate's coefficients, C_g(R_j) = sum_i Q_ji g_i with Q_ji the correlation of the query with
// the i-th real harmonic at grid rotation R_j, so the query's Q is made once (one grid per
// harmonic) and each candidate's whole coarse grid is one matrix-vector product, with no Fourier
// sums, local maxima or Newton steps. The grid's largest value is the search's starting point:
//   screen = sum over rotation groups G of
//            sqrt(max(0, sum_{s in G} f_s^2 (|a_s|^2 + |b_s|^2) - 2 max_j sum_{s in G} f_s^2
//            C_s(R_j))
//                 + sum_{s in G} |invariants above L' of a_s - of b_s|^2)
// (f_s: the sphere's factor in Comparer::features; a group is one sphere with each sphere on its
// own rotation, all of them with a shared one). It is at least the low-band bound (the grid's
// maximum is at most the search's), so it orders candidates as the bound would, roughly; it is not
// a lower bound of D and prunes nothing on its own.
#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "index/model_index.h"
#include "similarity/dissimilarity.h"
#include "similarity/so3_correlation.h"

namespace vp::server {

/// Candidates a screen takes at once, and what a grid's points are padded to a multiple of.
inline constexpr std::size_t kGridBatch = 4;
inline constexpr std::size_t kGridStride = 24;

class GridScreen {
 public:
  /// The query's side: per group, the rows of Q (one per term of its spheres' low bands, each
  /// over the grid's points padded to a multiple of kGridStride by repeating the last point).
  struct Query {
    std::vector<std::vector<float>> rows;  ///< per group, #terms x stride
    std::vector<double> energies;          ///< per group, sum f_s^2 |a_s|^2
    std::vector<float> features;           ///< the query's features row
  };

  /// For the SO(3) search of `comparer` (throws invalid_argument otherwise): bands 0..low_band
  /// (capped by the comparer's bands) on a grid of angle_steps x beta_steps x angle_steps.
  GridScreen(const Comparer& comparer, int low_band = 4, int angle_steps = 12, int beta_steps = 6);

  /// The weighted spheres, in kind order (the blocks of Comparer::features).
  const std::vector<SphereKind>& spheres() const { return kinds_; }
  /// Real coefficients of bands 0..low_band each sphere hands to operator().
  std::size_t terms() const { return terms_; }
  std::size_t grid_points() const { return points_; }

  /// The query's side, for every candidate of one query: its signature (of the comparer) and its
  /// features row (Comparer::features).
  Query prepare(const HarmonicSignature& signature, std::span<const float> features) const;
  /// The screens of 1..kGridBatch candidates into `out`: their features rows (Comparer::features)
  /// and, one candidate after the other, the first terms() coefficients of each of spheres().
  void operator()(const Query& query, std::span<const float* const> features,
                  std::span<const float> low, std::span<double> out) const;
  /// The screen of one query as ModelIndex::screened takes it (it refers to `query` and to this
  /// screen, which must outlive it).
  CandidateScreen candidate_screen(const Query& query) const;

 private:
  struct Group {
    std::vector<std::size_t> spheres;  // indices into kinds_
  };
  std::vector<SphereKind> kinds_;
  std::vector<double> factors_;  // f_s
  std::vector<Group> groups_;
  std::vector<float> mirror_signs_;  // (-1)^(l+m) per term (z -> -z), when mirrors count
  bool mirror_ = false;
  int low_band_ = 0;
  std::size_t terms_ = 0;
  std::size_t invariants_ = 0;  // per sphere in the features row
  std::size_t high_from_ = 0;   // first invariant above the low bands
  std::size_t points_ = 0;
  std::size_t stride_ = 0;
  std::shared_ptr<const So3Correlation> correlation_;
};

/// out[c] = max_j sum_i rows[i * stride + j] * b[c][i] over j < stride (a multiple of
/// kGridStride), for i < terms and each of the kGridBatch candidates c.
void largest_grid_values(const float* rows, std::size_t terms, std::size_t stride,
                         const float* const* b, float* out);

}  // namespace vp::server
