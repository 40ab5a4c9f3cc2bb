#pragma once
// Spherical-harmonic coefficients of a sphere of viewpoint values: the weighted least-squares fit
// of bands 0..L to the samples (each viewpoint weighted by its share of the sphere's area), and the
// complex coefficients that rotations act on through Wigner's D-matrices.
//
// Conventions: real harmonics Y_lm as real_spherical_harmonic (orthonormal, no Condon-Shortley
// phase), stored at index l^2 + l + m; complex harmonics with the Condon-Shortley phase, for which
// c_lm = (-1)^m (r_lm - i r_{l,-m}) / sqrt 2 (m > 0), c_l0 = r_l0, c_{l,-m} = (-1)^m conj(c_lm).
#include <complex>
#include <span>
#include <vector>

#include "sphere/viewpoint_sphere.h"

namespace vp {

/// Index of (l, m) in an array of coefficients of bands 0..L.
constexpr std::size_t harmonic_index(int l, int m) {
  return static_cast<std::size_t>(l * l + l + m);
}
/// Coefficients of bands 0..L: (L+1)^2.
constexpr std::size_t harmonic_count(int max_band) {
  return static_cast<std::size_t>((max_band + 1) * (max_band + 1));
}

/// The highest band a sphere of `viewpoint_count` samples determines well: (L+1)^2 <= N / 2.
int max_fitted_band(std::size_t viewpoint_count);

class SphericalHarmonicFit {
 public:
  /// The fit of bands 0..max_band on the viewpoints of `sphere`; throws invalid_argument when the
  /// sphere has too few viewpoints for that many bands (max_fitted_band).
  SphericalHarmonicFit(const ViewpointSphere& sphere, int max_band);

  int max_band() const { return max_band_; }
  std::size_t viewpoint_count() const { return viewpoint_count_; }

  /// #(L+1)^2 real coefficients of the #N values.
  std::vector<double> real_coefficients(std::span<const float> values) const;

 private:
  int max_band_ = 0;
  std::size_t viewpoint_count_ = 0;
  std::vector<double> projection_;  // (L+1)^2 x N: (Y^T W Y)^-1 Y^T W
};

/// Complex coefficients (Condon-Shortley) of a real function from its real coefficients.
std::vector<std::complex<double>> complex_coefficients(std::span<const double> real);
/// The same into `out` (of real.size()).
void complex_coefficients(std::span<const double> real, std::span<std::complex<double>> out);

/// The values of a band-limited function (real coefficients) at unit directions.
double evaluate_real_harmonics(std::span<const double> real, int max_band, const Vec3& unit);

}  // namespace vp
