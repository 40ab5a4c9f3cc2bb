#pragma once
// Wigner's small d-matrices d^l_mn(beta) of every band l <= L at one angle, with their first and
// second derivatives in beta: what a rotation R = R_Z(alpha) R_Y(beta) R_Z(gamma) does to spherical
// harmonic coefficients, D^l_mn(R) = exp(-i m alpha) d^l_mn(beta) exp(-i n gamma).
//
// This work is based on: P. J. Kostelec and D. N. Rockmore, "FFTs on the rotation group", J.
// Fourier Anal. Appl. 14 (2008) -- the three-term recurrence in l for fixed (m, n), seeded at
// l = max(|m|, |n|) by closed forms -- and the ladder form of the derivative,
// d/dbeta <lm|exp(-i beta J_y)|ln> = <lm|exp(-i beta J_y) (J_- - J_+) / 2|ln>.
#include <cstddef>
#include <vector>

namespace vp {

/// Entries of bands 0..l-1 before band l: sum of (2k+1)^2 = l (2l-1) (2l+1) / 3.
constexpr std::size_t wigner_band_offset(int l) {
  const auto k = static_cast<std::size_t>(l);
  return k * (2 * k - 1) * (2 * k + 1) / 3;
}

/// Index of (l, m, n), |m|, |n| <= l: band l is a (2l+1) x (2l+1) row-major block, rows m.
constexpr std::size_t wigner_index(int l, int m, int n) {
  return wigner_band_offset(l) + static_cast<std::size_t>((m + l) * (2 * l + 1) + (n + l));
}

/// d^l_mn(beta) for l = 0..max_band by wigner_index, and (when asked) d/dbeta and d^2/dbeta^2.
/// Only the rows m >= 0 are filled: the others follow from d^l_{-m,-n} = (-1)^(m-n) d^l_mn, and
/// the correlation of real functions needs only those (its terms come in conjugate pairs).
struct WignerD {
  std::vector<double> value, first, second;
};

/// The recurrence's coefficients for bands 0..max_band, computed once and shared (immutable).
class WignerDTables {
 public:
  explicit WignerDTables(int max_band);

  int max_band() const { return max_band_; }
  /// Fills `out` for this angle; the derivatives only when `derivatives`.
  void evaluate(double beta, WignerD& out, bool derivatives) const;

 private:
  int max_band_ = 0;
  // Per (m, n) with l0 = max(|m|, |n|): the seed's coefficient and exponents of cos(beta/2) and
  // sin(beta/2), then for l = l0..L-1 the recurrence's A_l, B_l and mn / (l (l+1)).
  struct Column {
    int m = 0, n = 0, l0 = 0;
    double seed = 0;
    int cos_power = 0, sin_power = 0;
    std::size_t first_step = 0;  ///< index of l0's step in steps_
  };
  struct Step {
    double a = 0, b = 0, c = 0;
  };
  std::vector<Column> columns_;
  std::vector<Step> steps_;
  std::vector<double> ladder_;  ///< by wigner_index: sqrt((l+n)(l-n+1)) / 2
};

/// d^l_mn(beta) of one entry by Wigner's closed formula (a sum; for tests).
double wigner_d_formula(int l, int m, int n, double beta);

}  // namespace vp
