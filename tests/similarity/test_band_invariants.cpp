// The band invariants (band_invariants.h): band 2's eigenvalues are those of the quadratic form
// the band is, have the band's norm, do not change under rotation, and their gap bounds the
// registered band distance from below while being at least the norms' gap.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "similarity/band_invariants.h"
#include "similarity/spherical_harmonic_fit.h"
#include "synthetic_spheres.h"

namespace vp {
namespace {

// A traceless symmetric matrix (a00 a11 a01 a02 a12; a22 = -a00 - a11).
Matrix3 traceless(std::mt19937& random) {
  std::normal_distribution<double> normal;
  const double a00 = normal(random), a11 = normal(random), a01 = normal(random),
               a02 = normal(random), a12 = normal(random);
  Matrix3 t;
  t.m = {a00, a01, a02, a01, a11, a12, a02, a12, -a00 - a11};
  return t;
}

// Real coefficients of bands 0..2 of x -> x^T T x on the sphere (exact: the form is band 2).
std::vector<float> coefficients_of(const Matrix3& t, const SphericalHarmonicFit& fit,
                                   const ViewpointSphere& sphere) {
  std::vector<float> values;
  for (const auto& p : sphere.positions) {
    const Vec3 u = normalized(p);
    values.push_back(static_cast<float>(dot(u, t * u)));
  }
  const std::vector<double> c = fit.real_coefficients(values);
  return {c.begin(), c.end()};
}

std::array<float, 5> band2(const std::vector<float>& c) {
  std::array<float, 5> out{};
  for (int m = -2; m <= 2; ++m) out[static_cast<std::size_t>(m + 2)] = c[harmonic_index(2, m)];
  return out;
}

double band2_norm(const std::vector<float>& c) {
  double sum = 0;
  for (float v : band2(c)) sum += double{v} * v;
  return std::sqrt(sum);
}

TEST(BandInvariants, Band2EigenvaluesAreTheQuadraticFormsScaledToTheBandsNorm) {
  const ViewpointSphere sphere = make_viewpoint_sphere(3);
  const SphericalHarmonicFit fit(sphere, 2);
  std::mt19937 random(5);
  for (int trial = 0; trial < 10; ++trial) {
    const Matrix3 t = traceless(random);
    const auto c = coefficients_of(t, fit, sphere);
    const auto b = band2(c);
    const auto e = quadrupole_eigenvalues(std::span<const float, 5>(b));
    EXPECT_GE(e[0], e[1]);
    EXPECT_GE(e[1], e[2]);
    EXPECT_NEAR(e[0] + e[1] + e[2], 0, 1e-5);
    EXPECT_NEAR(std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]), band2_norm(c), 1e-5);
    // The form's own eigenvalues, through its characteristic polynomial: det(T - e I) = 0.
    const double scale = std::sqrt(8 * std::numbers::pi / 15);
    for (double v : e) {
      Matrix3 shifted = t;
      for (std::size_t i = 0; i < 9; i += 4) shifted.m[i] -= v / scale;
      EXPECT_NEAR(determinant(shifted), 0, 1e-4) << trial;
    }
  }
}

TEST(BandInvariants, DoNotChangeUnderRotationAndBoundTheRegisteredDistance) {
  const ViewpointSphere sphere = make_viewpoint_sphere(3);
  const SphericalHarmonicFit fit(sphere, 2);
  std::mt19937 random(9);
  int tighter = 0;
  for (unsigned trial = 0; trial < 10; ++trial) {
    const Matrix3 t = traceless(random), u = traceless(random);
    const Matrix3 r = test::random_rotation(trial);
    const auto ct = coefficients_of(t, fit, sphere);
    const auto turned = coefficients_of(r * t * transpose(r), fit, sphere);
    std::vector<double> a, b;
    band_invariants(ct, 2, a);
    band_invariants(turned, 2, b);
    ASSERT_EQ(a.size(), band_invariant_count(2));
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-5) << trial << " " << i;
    // Against another form at any rotation: the eigenvalue gap is at most the band distance and
    // at least the norms' gap.
    const auto cu = coefficients_of(u, fit, sphere);
    std::vector<double> g;
    band_invariants(cu, 2, g);
    double gap = 0;
    for (std::size_t i = first_band_invariant(2); i < first_band_invariant(3); ++i) {
      gap += (a[i] - g[i]) * (a[i] - g[i]);
    }
    gap = std::sqrt(gap);
    for (unsigned k = 0; k < 20; ++k) {
      const Matrix3 q = test::random_rotation(100 + k + 20 * trial);
      const auto cq = coefficients_of(q * u * transpose(q), fit, sphere);
      double distance = 0;
      for (int m = -2; m <= 2; ++m) {
        const double d = double{ct[harmonic_index(2, m)]} - cq[harmonic_index(2, m)];
        distance += d * d;
      }
      EXPECT_LE(gap, std::sqrt(distance) + 1e-5);
    }
    const double norms = std::abs(band2_norm(ct) - band2_norm(cu));
    EXPECT_GE(gap, norms - 1e-6);
    if (gap > norms + 0.05 * band2_norm(ct)) ++tighter;
  }
  EXPECT_GE(tighter, 5);  // the eigenvalues say more than the norm
}

}  // namespace
}  // namespace vp
