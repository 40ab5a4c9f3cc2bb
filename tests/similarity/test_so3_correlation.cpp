// Wigner d-matrices, harmonic fits and the SO(3) correlation: closed forms, derivatives by finite
// differences, unitarity, exact reproduction of band-limited functions, the correlation against
// numerical quadrature, the fast search against brute force, and its maxima stationary by finite
// differences.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "common/error.h"
#include "similarity/so3_correlation.h"
#include "similarity/spherical_harmonic_fit.h"
#include "similarity/spherical_harmonics.h"
#include "synthetic_spheres.h"

namespace vp {
namespace {

constexpr double pi = std::numbers::pi;

TEST(WignerD, MatchesWignersFormula) {
  const WignerDTables tables(10);
  const WignerLayout& layout = tables.layout();
  WignerD d;
  for (double beta : {0.0, 0.3, 1.2, pi / 2, 2.9, pi}) {
    tables.evaluate(beta, d, false);
    for (int l = 0; l <= 10; ++l) {
      for (int m = 0; m <= l; ++m) {
        for (int n = -l; n <= l; ++n) {
          EXPECT_NEAR(d.value[layout.index(l, m, n)], wigner_d_formula(l, m, n, beta), 1e-10)
              << l << " " << m << " " << n << " beta " << beta;
        }
      }
    }
  }
}

TEST(WignerD, DerivativesMatchFiniteDifferences) {
  const WignerDTables tables(12);
  WignerD d, plus, minus;
  const double beta = 0.7, h = 1e-5;
  tables.evaluate(beta, d, true);
  tables.evaluate(beta + h, plus, true);
  tables.evaluate(beta - h, minus, true);
  for (int l = 0; l <= 12; ++l) {
    for (int m = 0; m <= l; ++m) {
      for (int n = -l; n <= l; ++n) {
        const std::size_t i = tables.layout().index(l, m, n);
        EXPECT_NEAR(d.first[i], (plus.value[i] - minus.value[i]) / (2 * h), 1e-6);
        EXPECT_NEAR(d.second[i], (plus.first[i] - minus.first[i]) / (2 * h), 1e-5);
      }
    }
  }
}

TEST(WignerD, RowsAreOrthonormal) {
  const WignerDTables tables(16);
  WignerD d;
  tables.evaluate(1.9, d, false);
  for (int l = 0; l <= 16; ++l) {
    for (int m = 0; m <= l; ++m) {
      for (int m2 = 0; m2 <= l; ++m2) {
        double dot = 0;
        for (int n = -l; n <= l; ++n) {
          dot += d.value[tables.layout().index(l, m, n)] * d.value[tables.layout().index(l, m2, n)];
        }
        EXPECT_NEAR(dot, m == m2 ? 1.0 : 0.0, 1e-9) << l << " " << m << " " << m2;
      }
    }
  }
}

std::vector<double> random_coefficients(int max_band, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  std::vector<double> c(harmonic_count(max_band));
  for (int l = 0; l <= max_band; ++l) {
    for (int m = -l; m <= l; ++m) c[harmonic_index(l, m)] = normal(rng) / (1.0 + l);
  }
  return c;
}

std::vector<float> sample_harmonics(const ViewpointSphere& sphere, std::span<const double> real,
                                    int max_band, const Matrix3& rotation = {}) {
  std::vector<float> values;
  for (const auto& p : sphere.positions) {
    values.push_back(static_cast<float>(
        evaluate_real_harmonics(real, max_band, transpose(rotation) * normalized(p))));
  }
  return values;
}

TEST(SphericalHarmonicFit, ReproducesBandLimitedFunctions) {
  const ViewpointSphere sphere = make_viewpoint_sphere(3);
  const SphericalHarmonicFit fit(sphere, 12);
  const auto truth = random_coefficients(12, 3);
  const auto fitted = fit.real_coefficients(sample_harmonics(sphere, truth, 12));
  for (std::size_t i = 0; i < truth.size(); ++i) EXPECT_NEAR(fitted[i], truth[i], 1e-5) << i;
}

TEST(SphericalHarmonicFit, RefusesMoreBandsThanTheSphereDetermines) {
  EXPECT_EQ(max_fitted_band(642), 16);
  EXPECT_EQ(max_fitted_band(162), 8);
  EXPECT_THROW(SphericalHarmonicFit(make_viewpoint_sphere(2), 9), Error);
}

TEST(SphericalHarmonicFit, ComplexCoefficientsOfARealFunctionAreConjugateSymmetric) {
  const auto real = random_coefficients(6, 9);
  const auto c = complex_coefficients(real);
  for (int l = 0; l <= 6; ++l) {
    for (int m = 1; m <= l; ++m) {
      const double sign = m % 2 == 0 ? 1.0 : -1.0;
      EXPECT_NEAR(std::abs(c[harmonic_index(l, -m)] - sign * std::conj(c[harmonic_index(l, m)])), 0,
                  1e-12);
    }
  }
  // Parseval: the complex basis is unitary like the real one.
  double real_energy = 0, complex_energy = 0;
  for (double r : real) real_energy += r * r;
  for (const auto& z : c) complex_energy += std::norm(z);
  EXPECT_NEAR(real_energy, complex_energy, 1e-12);
}

// C(R) = integral of f(x) g(R^T x) dx, by quadrature on a fine icosphere.
double quadrature_correlation(std::span<const double> f, std::span<const double> g, int max_band,
                              const Matrix3& rotation) {
  const ViewpointSphere fine = make_viewpoint_sphere(5);
  const std::vector<double> weights = viewpoint_area_weights(fine);
  double sum = 0;
  for (std::size_t i = 0; i < fine.size(); ++i) {
    const Vec3 u = normalized(fine.positions[i]);
    sum += weights[i] * evaluate_real_harmonics(f, max_band, u) *
           evaluate_real_harmonics(g, max_band, transpose(rotation) * u);
  }
  return sum;
}

TEST(So3Correlation, EqualsTheIntegralOfTheRotatedProduct) {
  const int band = 5;
  const auto f = random_coefficients(band, 11), g = random_coefficients(band, 12);
  CrossPower k(band);
  k.add(complex_coefficients(f), complex_coefficients(g), 1.0);
  const So3Correlation search(band);
  for (const EulerZyz angles :
       {EulerZyz{0.3, 1.1, -0.4}, EulerZyz{2.0, 0.05, 1.0}, EulerZyz{-1.0, 2.8, 0.7}}) {
    const CrossPower* powers[] = {&k};
    const double fast = search.correlations(powers, angles).front();
    const double slow = quadrature_correlation(f, g, band, rotation_from_euler(angles));
    EXPECT_NEAR(fast, slow, 1e-3 * (std::abs(slow) + 1)) << angles.alpha << " " << angles.beta;
  }
}

TEST(So3Correlation, FindsTheRotationOfARotatedCopy) {
  const ViewpointSphere sphere = make_viewpoint_sphere(3);
  const int band = 10;
  const SphericalHarmonicFit fit(sphere, band);
  const So3Correlation search(band);
  for (unsigned seed = 0; seed < 6; ++seed) {
    const auto bumps = test::random_bumps(40 + seed);
    const Matrix3 rotation = test::random_rotation(70 + seed);
    const auto fixed =
        complex_coefficients(fit.real_coefficients(test::sample_sphere(sphere, bumps, rotation)));
    const auto floating =
        complex_coefficients(fit.real_coefficients(test::sample_sphere(sphere, bumps)));
    CrossPower k(band);
    k.add(fixed, floating, 1.0);
    const CorrelationMaximum best = search.maximize(k);
    EXPECT_LT(rotation_angle_between(rotation_from_euler(best.angles), rotation), 1.0) << seed;
    double energy = 0;
    for (const auto& c : fixed) energy += std::norm(c);
    EXPECT_NEAR(best.value, energy, 1e-3 * energy);
  }
}

TEST(So3Correlation, FastSearchFindsTheBruteForceMaximum) {
  const ViewpointSphere sphere = make_viewpoint_sphere(3);
  const int band = 12;
  const SphericalHarmonicFit fit(sphere, band);
  const So3Correlation search(band);
  int same = 0, pairs = 0;
  for (unsigned seed = 0; seed < 12; ++seed) {
    const auto f = complex_coefficients(
        fit.real_coefficients(test::sample_sphere(sphere, test::random_bumps(100 + seed, 5))));
    const auto g = complex_coefficients(fit.real_coefficients(test::sample_sphere(
        sphere, test::random_bumps(200 + seed, 7), test::random_rotation(seed))));
    CrossPower k(band);
    k.add(f, g, 1.0);
    const double fast = search.maximize(k).value;
    const double slow = search.maximize_exhaustively(k, 48, 24, 16).value;
    EXPECT_LE(fast, slow + 1e-9 * std::abs(slow));
    same += fast >= slow - 1e-6 * std::abs(slow);
    ++pairs;
  }
  EXPECT_EQ(same, pairs);
}

// Newton's method alone from a start in the search's basin (its own maximum, or that turned by
// a few degrees) reaches the search's maximum; from any start it stays a value of C, so at most
// the brute-force maximum, and from several starts it is the best of them.
TEST(So3Correlation, NewtonFromAStartInTheBasinReachesTheSearchsMaximum) {
  const So3Correlation search(8);  // the registration's bands
  const ViewpointSphere sphere = make_viewpoint_sphere(3);
  const SphericalHarmonicFit fit(sphere, search.max_band());
  auto coefficients = [&](unsigned seed, const Matrix3& rotation) {
    const auto values = test::sample_sphere(sphere, test::random_bumps(seed, 5), rotation);
    return complex_coefficients(fit.real_coefficients(values));
  };
  for (unsigned seed = 0; seed < 8; ++seed) {
    CrossPower k(search.max_band());
    k.add(coefficients(300 + seed, Matrix3{}),
          coefficients(300 + seed, test::random_rotation(400 + seed)), 1.0);
    const CorrelationMaximum best = search.maximize(k);
    const double tolerance = 1e-9 * std::abs(best.value);
    const EulerZyz own[] = {best.angles};
    EXPECT_NEAR(search.maximize_from(k, own).value, best.value, tolerance) << seed;
    const EulerZyz near[] = {
        {best.angles.alpha + 0.08, best.angles.beta - 0.05, best.angles.gamma + 0.06}};
    EXPECT_NEAR(search.maximize_from(k, near).value, best.value, tolerance) << seed;
    const double slow = search.maximize_exhaustively(k, 36, 18, 16).value;
    const EulerZyz anywhere[] = {{0.1, 0.2, 0.3}, {2.0, 2.5, -1.0}, {-2.5, 1.2, 0.4}};
    double each = -std::numeric_limits<double>::infinity();
    for (const EulerZyz& at : anywhere) {
      const EulerZyz one[] = {at};
      const double value = search.maximize_from(k, one).value;
      EXPECT_LE(value, slow + tolerance) << seed;
      each = std::max(each, value);
    }
    EXPECT_DOUBLE_EQ(search.maximize_from(k, anywhere).value, each) << seed;
  }
}

// Newton's method stops where the analytic gradient vanishes: if the derivative sums were wrong,
// the point returned would not be a maximum of C. Checked by central differences of C itself in
// each Euler angle, for the low-band bound's grid (band 4 on 12 x 6 x 12: the compiled 12-step
// loops), the registration's (band 8 on 40 x 20 x 40) and a grid of other sizes.
TEST(So3Correlation, MaximaAreStationaryByFiniteDifferences) {
  struct Case {
    int band, steps, betas;
  };
  for (const Case c : {Case{4, 12, 6}, Case{8, 40, 20}, Case{6, 26, 13}}) {
    So3SearchSettings settings;
    settings.coarse_band = c.band;
    settings.coarse_angle_steps = c.steps;
    settings.coarse_beta_steps = c.betas;
    const So3Correlation search(c.band, settings);
    for (unsigned seed = 0; seed < 4; ++seed) {
      CrossPower k(c.band);
      k.add(complex_coefficients(random_coefficients(c.band, 300 + seed)),
            complex_coefficients(random_coefficients(c.band, 400 + seed)), 1.0);
      const CorrelationMaximum best = search.maximize(k);
      const CrossPower* powers[] = {&k};
      auto at = [&](double da, double db, double dg) {
        const EulerZyz x{best.angles.alpha + da, best.angles.beta + db, best.angles.gamma + dg};
        return search.correlations(powers, x).front();
      };
      const double value = at(0, 0, 0), scale = std::abs(value) + 1;
      EXPECT_NEAR(best.value, value, 1e-12 * scale);
      const double h = 1e-4;
      const double gradient[3] = {(at(h, 0, 0) - at(-h, 0, 0)) / (2 * h),
                                  (at(0, h, 0) - at(0, -h, 0)) / (2 * h),
                                  (at(0, 0, h) - at(0, 0, -h)) / (2 * h)};
      for (const double g : gradient) EXPECT_LT(std::abs(g), 1e-6 * scale) << c.band << " " << seed;
      for (const double step : {1e-2, -1e-2}) {  // and a maximum, not a saddle, along each axis
        EXPECT_LE(at(step, 0, 0), value + 1e-12 * scale);
        EXPECT_LE(at(0, step, 0), value + 1e-12 * scale);
        EXPECT_LE(at(0, 0, step), value + 1e-12 * scale);
      }
    }
  }
}

}  // namespace
}  // namespace vp
