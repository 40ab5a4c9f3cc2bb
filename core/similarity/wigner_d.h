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
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace vp {

/// Where the entries of (l, m, n), 0 <= m <= l, |n| <= l, l <= L live: by column (m, n), each
/// holding l = max(m, |n|) .. L contiguously (the recurrence runs down a column and the
/// correlation sums over l), columns m-major then n. Only rows m >= 0: the others follow from
/// d^l_{-m,-n} = (-1)^(m-n) d^l_mn, and the correlation of real functions needs only those.
class WignerLayout {
 public:
  static constexpr int largest_band = 64;  ///< the largest max_band accepted
  explicit WignerLayout(int max_band);

  int max_band() const { return max_band_; }
  std::size_t size() const { return size_; }
  static int first_band(int m, int n) { return m > std::abs(n) ? m : std::abs(n); }
  /// Index of (first_band(m, n), m, n); column entries follow it by l.
  std::size_t column(int m, int n) const {
    return columns_[static_cast<std::size_t>(m * (2 * max_band_ + 1) + n + max_band_)];
  }
  std::size_t index(int l, int m, int n) const {
    return column(m, n) + static_cast<std::size_t>(l - first_band(m, n));
  }

 private:
  int max_band_ = 0;
  std::size_t size_ = 0;
  std::vector<std::size_t> columns_;
};

/// d^l_mn(beta) by a WignerLayout, and (when asked) d/dbeta and d^2/dbeta^2.
struct WignerD {
  std::vector<double> value, first, second;
};

/// The recurrence's coefficients for bands 0..max_band, computed once and shared (immutable).
class WignerDTables {
 public:
  explicit WignerDTables(int max_band);

  int max_band() const { return layout_.max_band(); }
  const WignerLayout& layout() const { return layout_; }
  /// Fills `out` for this angle; the derivatives only when `derivatives`.
  void evaluate(double beta, WignerD& out, bool derivatives) const;

  /// Of each entry (by layout index): its column's number (m-major, as the layout's columns) and
  /// its m and n, for sums over all entries at once.
  const std::vector<std::uint32_t>& entry_column() const { return entry_column_; }
  const std::vector<double>& entry_m() const { return entry_m_; }
  const std::vector<double>& entry_n() const { return entry_n_; }

 private:
  WignerLayout layout_;
  // Per column (m, n): the seed d^{l0}_mn = seed cos(beta/2)^p sin(beta/2)^q, then for l = l0..L-1
  // the recurrence's A_l, B_l and mn / (l (l+1)) (in the layout's order, one step per entry).
  struct Column {
    double seed = 0;
    int cos_power = 0, sin_power = 0;
  };
  struct Step {
    double a = 0, b = 0, c = 0;
  };
  std::vector<Column> columns_;
  std::vector<Step>
      steps_;  ///< by layout index: the step that produced that entry from the two before
  // Ladder coefficients sqrt((l+n)(l-n+1)) / 2 by layout index (down) and for -n (up).
  std::vector<double> down_, up_;
  std::vector<std::size_t> down_index_, up_index_;  ///< layout index of (l, m, n-1), (l, m, n+1)
  std::vector<std::uint32_t> entry_column_;
  std::vector<double> entry_m_, entry_n_;
};

/// d^l_mn(beta) of one entry by Wigner's closed formula (a sum; for tests).
double wigner_d_formula(int l, int m, int n, double beta);

}  // namespace vp
