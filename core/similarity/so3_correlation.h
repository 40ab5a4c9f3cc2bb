#pragma once
// The correlation of two band-limited functions on the sphere over every rotation,
//   C(R) = integral of f(x) g(R^T x) dx = Re sum_l sum_mn conj(f_lm) D^l_mn(R) g_ln,
// and its maximum over SO(3): the rotation that best registers g onto f in L2, since
// ||f - R g||^2 = ||f||^2 + ||g||^2 - 2 C(R) (thesis 7.2 with the interpolator replaced by the
// functions' harmonic expansions, so any rotation is exact).
//
// This work is based on: P. J. Kostelec and D. N. Rockmore, "FFTs on the rotation group" (2008)
// and M. Kazhdan's ShapeSPH (correlation of spherical functions over SO(3) on a grid of Euler
// angles by Fourier sums in alpha and gamma): a coarse grid of the low bands locates the basins,
// then Newton's method on the exact band-limited C (analytic gradient and Hessian in the Euler
// angles) finishes each.
#include <array>
#include <complex>
#include <span>
#include <vector>

#include "similarity/rotation.h"
#include "similarity/wigner_d.h"

namespace vp {

/// Euler angles of R = R_Z(alpha) R_Y(beta) R_Z(gamma), radians.
struct EulerZyz {
  double alpha = 0, beta = 0, gamma = 0;
};

Matrix3 rotation_from_euler(const EulerZyz& angles);

/// K^l_mn = sum_s w_s conj(f_s,lm) g_s,ln of pairs of real functions given by complex coefficients
/// (index l^2 + l + m), rows m >= 0 only, by a WignerLayout (real and imaginary parts apart): C(R)
/// is a linear function of it.
class CrossPower {
 public:
  explicit CrossPower(int max_band);

  int max_band() const { return layout_.max_band(); }
  const WignerLayout& layout() const { return layout_; }
  /// Adds weight * conj(f_lm) g_ln; f and g hold bands 0..max_band (at least).
  void add(std::span<const std::complex<double>> fixed,
           std::span<const std::complex<double>> floating, double weight);
  /// Back to zero (buffers kept).
  void clear();
  /// Adds weight * other (same band).
  void add(const CrossPower& other, double weight);
  /// The cross power of g mirrored by z -> -z (the coefficient (l, n) times (-1)^(l+n)).
  CrossPower mirrored() const;
  const std::vector<double>& real() const { return real_; }
  const std::vector<double>& imaginary() const { return imaginary_; }

 private:
  WignerLayout layout_;
  std::vector<double> real_, imaginary_;
};

struct So3SearchSettings {
  int coarse_band = 8;          ///< bands of the coarse grid
  int coarse_angle_steps = 40;  ///< alpha and gamma steps of the coarse grid over [0, 2 pi)
  int coarse_beta_steps = 20;   ///< beta steps over (0, pi)
  std::size_t peaks = 8;        ///< local maxima of the coarse grid screened (one evaluation each)
  std::size_t finished = 4;     ///< of those, the most promising refined by Newton's method
};

/// The settings of a search limited to `band` on a coarse grid of `angle_steps` x `beta_steps` x
/// `angle_steps`, raised to the least that band needs (2 band + 1 angle steps, 2 beta steps).
So3SearchSettings low_band_search(int band, int angle_steps, int beta_steps);

/// C and its derivatives in (alpha, beta, gamma) at one point.
struct CorrelationDerivatives {
  double value = 0;
  std::array<double, 3> gradient{};  ///< d/dalpha, d/dbeta, d/dgamma
  std::array<double, 6> hessian{};   ///< aa, ab, ag, bb, bg, gg
};

struct CorrelationMaximum {
  EulerZyz angles;
  double value = 0;  ///< C at the angles (all bands)
};

/// The search for one band limit; immutable and safe to share between threads.
class So3Correlation {
 public:
  So3Correlation(int max_band, const So3SearchSettings& settings = {});

  int max_band() const { return max_band_; }

  /// The rotation maximizing C (7.2): coarse grid of the low bands, then Newton on all bands
  /// from the best `peaks` local maxima.
  CorrelationMaximum maximize(const CrossPower& k) const;

  /// The best maximum Newton's method reaches on all bands from each of `starts` (no grid): a
  /// local maximum of C, the one `maximize` finds when a start lies in its basin (e.g. the maximum
  /// of the low bands alone), at most C's global maximum. `starts` is not empty.
  /// At most `steps` Newton steps from each start: fewer give a lower value (a rotation less
  /// well refined), never a higher one.
  CorrelationMaximum maximize_from(const CrossPower& k, std::span<const EulerZyz> starts,
                                   int steps = 30) const;

  /// The same by brute force (a dense grid of all bands, Newton from the `starts` best grid
  /// points): the reference the fast search is checked against. Slow.
  CorrelationMaximum maximize_exhaustively(const CrossPower& k, int angle_steps, int beta_steps,
                                           std::size_t starts) const;

  /// C on the coarse grid (bands 0..coarse_band), beta-major then alpha then gamma, into `values`
  /// (its buffer reused): what the search's first step sees. Linear in the cross power, and no
  /// value exceeds the maximum.
  void coarse_values(const CrossPower& k, std::vector<float>& values) const;
  /// Points of the coarse grid.
  std::size_t coarse_points() const;

  /// C(R) of each cross power at the angles (all bands).
  std::vector<double> correlations(std::span<const CrossPower* const> powers,
                                   const EulerZyz& angles) const;

 private:
  // A grid of Euler angles with the phase tables of its bands: cos and sin of m alpha_a
  // (m = 0..band) and of n gamma_c (n = -band..band), angle index last.
  struct Grid {
    Grid(int band, int angle_steps, int beta_steps);
    EulerZyz angles(std::size_t j, std::size_t a, std::size_t c) const;
    int band = 0, angle_steps = 0;
    std::vector<double> betas;
    std::vector<float> cos_m, sin_m, cos_n, sin_n;
  };
  // Values of C on a grid of (beta, alpha, gamma) for the bands of `tables`, beta-major, into
  // `values` (its buffer reused); the d-matrices at the grid's betas from `precomputed` when given.
  void grid_values(const CrossPower& k, const WignerDTables& tables, const Grid& grid,
                   const std::vector<WignerD>* precomputed, std::vector<float>& values) const;
  std::vector<EulerZyz> best_local_maxima(const std::vector<float>& values, const Grid& grid,
                                          std::size_t count) const;
  // A starting point with C and its derivatives there, and the quadratic model's maximum.
  struct Start {
    EulerZyz angles;
    CorrelationDerivatives local;
    double predicted = 0;
  };
  Start start_at(const CrossPower& k, const EulerZyz& at) const;
  CorrelationMaximum newton(const CrossPower& k, const Start& start, int max_steps = 30) const;

  int max_band_ = 0;
  So3SearchSettings settings_;
  WignerDTables tables_;
  WignerDTables coarse_tables_;
  Grid coarse_grid_;
  std::vector<WignerD> coarse_d_;  // at each coarse beta, bands 0..coarse_band
};

}  // namespace vp
