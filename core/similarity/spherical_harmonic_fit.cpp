#include "similarity/spherical_harmonic_fit.h"

#include <cmath>
#include <numbers>
#include <string>

#include "common/error.h"
#include "similarity/spherical_harmonics.h"

namespace vp {

namespace {

// Solves A X = B in place for symmetric positive definite A (#n x #n) and #n x #columns B, by
// Cholesky; A is overwritten by its factor.
void cholesky_solve(std::vector<double>& a, std::vector<double>& b, std::size_t n,
                    std::size_t columns) {
  for (std::size_t j = 0; j < n; ++j) {
    double diagonal = a[j * n + j];
    for (std::size_t k = 0; k < j; ++k) diagonal -= a[j * n + k] * a[j * n + k];
    VP_CHECK(diagonal > 0);
    const double root = std::sqrt(diagonal);
    a[j * n + j] = root;
    for (std::size_t i = j + 1; i < n; ++i) {
      double sum = a[i * n + j];
      for (std::size_t k = 0; k < j; ++k) sum -= a[i * n + k] * a[j * n + k];
      a[i * n + j] = sum / root;
    }
  }
  for (std::size_t c = 0; c < columns; ++c) {
    for (std::size_t i = 0; i < n; ++i) {  // L y = b
      double sum = b[i * columns + c];
      for (std::size_t k = 0; k < i; ++k) sum -= a[i * n + k] * b[k * columns + c];
      b[i * columns + c] = sum / a[i * n + i];
    }
    for (std::size_t i = n; i-- > 0;) {  // L^T x = y
      double sum = b[i * columns + c];
      for (std::size_t k = i + 1; k < n; ++k) sum -= a[k * n + i] * b[k * columns + c];
      b[i * columns + c] = sum / a[i * n + i];
    }
  }
}

}  // namespace

int max_fitted_band(std::size_t viewpoint_count) {
  int band = 0;
  while (harmonic_count(band + 1) * 2 <= viewpoint_count) ++band;
  return band;
}

SphericalHarmonicFit::SphericalHarmonicFit(const ViewpointSphere& sphere, int max_band)
    : max_band_(max_band), viewpoint_count_(sphere.size()) {
  if (max_band < 0 || max_band > max_fitted_band(sphere.size())) {
    throw Error(ErrorCode::invalid_argument, "spherical harmonic bands must be in [0, " +
                                                 std::to_string(max_fitted_band(sphere.size())) +
                                                 "] for " + std::to_string(sphere.size()) +
                                                 " viewpoints");
  }
  const std::size_t n = sphere.size(), c = harmonic_count(max_band);
  const std::vector<double> weights = viewpoint_area_weights(sphere);
  std::vector<double> basis(n * c);  // Y: #N x C
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 u = normalized(sphere.positions[i]);
    for (int l = 0; l <= max_band; ++l) {
      for (int m = -l; m <= l; ++m) {
        basis[i * c + harmonic_index(l, m)] = real_spherical_harmonic(l, m, u.x, u.y, u.z);
      }
    }
  }
  // Normal equations Y^T W Y x = Y^T W f with a tiny ridge for rounding safety; the quadrature
  // makes Y^T W Y close to the identity, so it is well conditioned.
  std::vector<double> normal(c * c, 0.0);
  projection_.assign(c * n, 0.0);  // Y^T W, then solved in place
  for (std::size_t i = 0; i < n; ++i) {
    const double* y = basis.data() + i * c;
    for (std::size_t p = 0; p < c; ++p) {
      const double wy = weights[i] * y[p];
      projection_[p * n + i] = wy;
      for (std::size_t q = 0; q <= p; ++q) normal[p * c + q] += wy * y[q];
    }
  }
  for (std::size_t p = 0; p < c; ++p) {
    for (std::size_t q = 0; q < p; ++q) normal[q * c + p] = normal[p * c + q];
    normal[p * c + p] += 1e-10;
  }
  cholesky_solve(normal, projection_, c, n);
}

std::vector<double> SphericalHarmonicFit::real_coefficients(std::span<const float> values) const {
  if (values.size() != viewpoint_count_) {
    throw Error(ErrorCode::invalid_argument, "harmonic fit: sphere size does not match the fit");
  }
  const std::size_t n = viewpoint_count_, c = harmonic_count(max_band_);
  std::vector<double> out(c, 0.0);
  for (std::size_t p = 0; p < c; ++p) {
    const double* row = projection_.data() + p * n;
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i) sum += row[i] * values[i];
    out[p] = sum;
  }
  return out;
}

void complex_coefficients(std::span<const double> real, std::span<std::complex<double>> out) {
  const int max_band =
      static_cast<int>(std::lround(std::sqrt(static_cast<double>(real.size())))) - 1;
  VP_CHECK(harmonic_count(max_band) == real.size() && out.size() == real.size());
  const double root_half = std::numbers::sqrt2 / 2;
  for (int l = 0; l <= max_band; ++l) {
    out[harmonic_index(l, 0)] = real[harmonic_index(l, 0)];
    for (int m = 1; m <= l; ++m) {
      const double sign = m % 2 == 0 ? 1.0 : -1.0;
      const std::complex<double> c =
          sign * root_half *
          std::complex<double>(real[harmonic_index(l, m)], -real[harmonic_index(l, -m)]);
      out[harmonic_index(l, m)] = c;
      out[harmonic_index(l, -m)] = sign * std::conj(c);
    }
  }
}

std::vector<std::complex<double>> complex_coefficients(std::span<const double> real) {
  std::vector<std::complex<double>> out(real.size());
  complex_coefficients(real, out);
  return out;
}

double evaluate_real_harmonics(std::span<const double> real, int max_band, const Vec3& unit) {
  VP_CHECK(real.size() == harmonic_count(max_band));
  double sum = 0;
  for (int l = 0; l <= max_band; ++l) {
    for (int m = -l; m <= l; ++m) {
      sum += real[harmonic_index(l, m)] * real_spherical_harmonic(l, m, unit.x, unit.y, unit.z);
    }
  }
  return sum;
}

}  // namespace vp
