#include "similarity/spherical_harmonics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/error.h"

namespace vp {

namespace {

// Associated Legendre P_l^m(x) for m >= 0 without the Condon-Shortley phase (standard recurrence).
double associated_legendre(int l, int m, double x) {
  double pmm = 1;
  const double s = std::sqrt(std::max(0.0, 1 - x * x));
  for (int i = 1; i <= m; ++i) pmm *= (2 * i - 1) * s;
  if (l == m) return pmm;
  double pmm1 = x * (2 * m + 1) * pmm;
  if (l == m + 1) return pmm1;
  double pll = 0;
  for (int ll = m + 2; ll <= l; ++ll) {
    pll = ((2 * ll - 1) * x * pmm1 - (ll + m - 1) * pmm) / (ll - m);
    pmm = pmm1;
    pmm1 = pll;
  }
  return pll;
}

// Area of the spherical triangle of unit vectors a, b, c (Van Oosterom & Strackee).
double spherical_triangle_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double numerator = std::abs(dot(a, cross(b, c)));
  const double denominator = 1 + dot(a, b) + dot(b, c) + dot(c, a);
  return 2 * std::atan2(numerator, denominator);
}

}  // namespace

std::vector<double> viewpoint_area_weights(const ViewpointSphere& sphere) {
  std::vector<Vec3> unit;
  for (const auto& p : sphere.positions) unit.push_back(normalized(p));
  std::vector<double> weights(sphere.size(), 0.0);
  for (const auto& f : sphere.faces) {
    const double third = spherical_triangle_area(unit[f[0]], unit[f[1]], unit[f[2]]) / 3;
    for (auto v : f) weights[v] += third;
  }
  return weights;
}

double real_spherical_harmonic(int l, int m, double x, double y, double z) {
  const int am = std::abs(m);
  double factorial_ratio = 1;  // (l - |m|)! / (l + |m|)!
  for (int i = l - am + 1; i <= l + am; ++i) factorial_ratio /= i;
  const double k = std::sqrt((2 * l + 1) / (4 * std::numbers::pi) * factorial_ratio);
  const double phi = std::atan2(y, x);
  const double p = associated_legendre(l, am, std::clamp(z, -1.0, 1.0));
  if (m == 0) return k * p;
  return std::numbers::sqrt2 * k * p * (m > 0 ? std::cos(m * phi) : std::sin(am * phi));
}

SphericalHarmonicBasis::SphericalHarmonicBasis(const ViewpointSphere& sphere, int max_band)
    : max_band_(max_band) {
  if (max_band < 0 || max_band > 32) {
    throw Error(ErrorCode::invalid_argument, "spherical harmonic bands must be in [0, 32]");
  }
  const std::size_t n = sphere.size();
  std::vector<Vec3> unit;
  for (const auto& p : sphere.positions) unit.push_back(normalized(p));
  weights_ = viewpoint_area_weights(sphere);
  const std::size_t coefficients = static_cast<std::size_t>((max_band + 1) * (max_band + 1));
  basis_.resize(n * coefficients);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t c = 0;
    for (int l = 0; l <= max_band; ++l) {
      for (int m = -l; m <= l; ++m) {
        basis_[i * coefficients + c++] =
            real_spherical_harmonic(l, m, unit[i].x, unit[i].y, unit[i].z);
      }
    }
  }
}

std::vector<float> SphericalHarmonicBasis::band_energies(std::span<const float> values) const {
  const std::size_t n = weights_.size();
  if (values.size() != n) {
    throw Error(ErrorCode::invalid_argument, "band energies: sphere size does not match the basis");
  }
  const std::size_t coefficients = static_cast<std::size_t>((max_band_ + 1) * (max_band_ + 1));
  std::vector<double> c(coefficients, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double w = weights_[i] * values[i];
    const double* y = basis_.data() + i * coefficients;
    for (std::size_t k = 0; k < coefficients; ++k) c[k] += w * y[k];
  }
  // sum_v x_v^2 ~ (N / 4 pi) * integral of x^2: the scale of (7.1).
  const double to_viewpoint_sum = std::sqrt(static_cast<double>(n) / (4 * std::numbers::pi));
  std::vector<float> energies;
  std::size_t k = 0;
  for (int l = 0; l <= max_band_; ++l) {
    double sum = 0;
    for (int m = -l; m <= l; ++m, ++k) sum += c[k] * c[k];
    energies.push_back(static_cast<float>(std::sqrt(sum) * to_viewpoint_sum));
  }
  return energies;
}

double band_energy_lower_bound(std::span<const float> a, std::span<const float> b) {
  VP_CHECK(a.size() == b.size());
  double sum = 0;
  for (std::size_t l = 0; l < a.size(); ++l) {
    const double d = static_cast<double>(a[l]) - b[l];
    sum += d * d;
  }
  return std::sqrt(sum);
}

}  // namespace vp
