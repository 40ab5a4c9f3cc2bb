#include "similarity/band_invariants.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/error.h"
#include "similarity/spherical_harmonic_fit.h"

namespace vp {

namespace {

// Eigenvalues, decreasing, of a symmetric 3 x 3 matrix (a00 a11 a22 a01 a02 a12), by the
// trigonometric solution of its characteristic cubic (O. K. Smith, CACM 4(4), 1961).
std::array<double, 3> symmetric_eigenvalues(double a00, double a11, double a22, double a01,
                                            double a02, double a12) {
  const double q = (a00 + a11 + a22) / 3;
  const double off = a01 * a01 + a02 * a02 + a12 * a12;
  const double p2 = (a00 - q) * (a00 - q) + (a11 - q) * (a11 - q) + (a22 - q) * (a22 - q) + 2 * off;
  if (p2 <= 0) return {q, q, q};
  const double p = std::sqrt(p2 / 6);
  const double b00 = (a00 - q) / p, b11 = (a11 - q) / p, b22 = (a22 - q) / p;
  const double b01 = a01 / p, b02 = a02 / p, b12 = a12 / p;
  const double det =
      b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) + b02 * (b01 * b12 - b11 * b02);
  const double phi = std::acos(std::clamp(det / 2, -1.0, 1.0)) / 3;
  const double largest = q + 2 * p * std::cos(phi);
  const double smallest = q + 2 * p * std::cos(phi + 2 * std::numbers::pi / 3);
  return {largest, 3 * q - largest - smallest, smallest};
}

}  // namespace

std::array<double, 3> quadrupole_eigenvalues(std::span<const float, 5> c) {
  // With the real harmonics of real_spherical_harmonic (no Condon-Shortley phase),
  // f = sum_m c_m Y_2m = x^T T x on the sphere for T = sqrt(15 / pi) / 4 times
  //   [c2 - c0/sqrt3, c-2, c1; c-2, -c2 - c0/sqrt3, c-1; c1, c-1, 2 c0/sqrt3] (= T'),
  // and ||T'||_F^2 = 2 sum_m c_m^2: the eigenvalues of T' / sqrt 2 have the band's norm.
  const double c0 = c[2] / std::numbers::sqrt3;
  const double s = std::numbers::sqrt2 / 2;
  return symmetric_eigenvalues(s * (c[4] - c0), s * (-c[4] - c0), s * 2 * c0, s * c[0], s * c[3],
                               s * c[1]);
}

double band_norm(std::span<const float> c, int l) {
  double sum = 0;
  for (int m = -l; m <= l; ++m) sum += double{c[harmonic_index(l, m)]} * c[harmonic_index(l, m)];
  return std::sqrt(sum);
}

std::size_t band_invariant_count(int max_band) {
  return first_band_invariant(max_band + 1);
}

std::size_t first_band_invariant(int l) {
  return static_cast<std::size_t>(l <= 2 ? l : l + 2);
}

void band_invariants(std::span<const float> c, int max_band, std::vector<double>& out) {
  VP_CHECK(c.size() >= harmonic_count(max_band));
  out.clear();
  for (int l = 0; l <= max_band; ++l) {
    if (l == 2) {
      const auto eigenvalues = quadrupole_eigenvalues(c.subspan<harmonic_index(2, -2), 5>());
      out.insert(out.end(), eigenvalues.begin(), eigenvalues.end());
      continue;
    }
    out.push_back(band_norm(c, l));
  }
}

}  // namespace vp
