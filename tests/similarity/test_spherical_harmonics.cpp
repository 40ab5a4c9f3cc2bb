#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "similarity/prefilter_features.h"
#include "similarity/registration.h"
#include "similarity/spherical_harmonics.h"
#include "synthetic_spheres.h"

namespace vp {
namespace {

TEST(SphericalHarmonics, AreOrthonormalUnderIcosphereQuadrature) {
  const ViewpointSphere sphere = make_viewpoint_sphere(4);
  // Y_00 = 1 / sqrt(4 pi); <Y_lm, Y_l'm'> ~ delta by quadrature on 2562 points.
  EXPECT_NEAR(real_spherical_harmonic(0, 0, 0, 0, 1), 0.5 / std::sqrt(std::numbers::pi), 1e-12);
  const SphericalHarmonicBasis basis(sphere, 4);
  for (int l = 0; l <= 4; ++l) {
    for (int m = -l; m <= l; ++m) {
      std::vector<float> values;
      for (const auto& p : sphere.positions) {
        const Vec3 u = normalized(p);
        values.push_back(static_cast<float>(real_spherical_harmonic(l, m, u.x, u.y, u.z)));
      }
      const auto energies = basis.band_energies(values);
      const double scale = std::sqrt(static_cast<double>(sphere.size()) / (4 * std::numbers::pi));
      for (int k = 0; k <= 4; ++k) {
        EXPECT_NEAR(energies[static_cast<std::size_t>(k)] / scale, k == l ? 1.0 : 0.0, 0.02)
            << l << " " << m << " band " << k;
      }
    }
  }
}

TEST(SphericalHarmonics, BandEnergiesAreRotationInvariant) {
  const ViewpointSphere sphere = make_viewpoint_sphere(3);
  const SphericalHarmonicBasis basis(sphere, 8);
  const auto bumps = test::random_bumps(21);
  const auto a = basis.band_energies(test::sample_sphere(sphere, bumps));
  const auto b = basis.band_energies(test::sample_sphere(sphere, bumps, test::random_rotation(4)));
  double norm = 0;
  for (float e : a) norm += e * e;
  EXPECT_LT(band_energy_lower_bound(a, b), 0.01 * std::sqrt(norm));
}

TEST(SphericalHarmonics, BoundRegisteredDistanceFromBelow) {
  const ViewpointSphere sphere = make_viewpoint_sphere(3);
  const SphericalHarmonicBasis basis(sphere, 8);
  RegistrationSettings settings;
  settings.search = RotationSearch::so3;
  settings.interpolation = Interpolation::barycentric;
  const auto plan = make_registration_plan(3, settings);
  int informative = 0;
  for (unsigned seed = 0; seed < 8; ++seed) {
    const auto f = test::sample_sphere(sphere, test::random_bumps(500 + seed));
    const auto g =
        test::sample_sphere(sphere, test::random_bumps(600 + seed, 3 + static_cast<int>(seed)),
                            test::random_rotation(seed));
    const double registered = register_spheres(*plan, f, g, true).distance;
    const double bound = band_energy_lower_bound(basis.band_energies(f), basis.band_energies(g));
    // Tolerance for quadrature and interpolation: 2 percent.
    EXPECT_LE(bound, 1.02 * registered) << seed;
    if (bound > 0.3 * registered) ++informative;
  }
  EXPECT_GE(informative, 4);  // a bound that is not trivially zero
}

}  // namespace
}  // namespace vp

namespace vp {
namespace {

TEST(PrefilterFeatures, BoundTheCombinedDissimilarityFromBelow) {
  const ViewpointSphere sphere = make_viewpoint_sphere(2);
  const SphericalHarmonicBasis basis(sphere, prefilter_max_band);
  SimilaritySettings settings;
  settings.registration.search = RotationSearch::so3;
  settings.registration.interpolation = Interpolation::barycentric;
  const Comparer comparer(2, settings);
  auto descriptor = [&](unsigned seed, const Matrix3& rotation) {
    Descriptor d;
    d.settings.viewpoints = sphere.size();
    d.vmi = test::sample_sphere(sphere, test::random_bumps(seed), rotation);
    d.saliency = test::sample_sphere(sphere, test::random_bumps(seed + 1000, 4), rotation);
    return d;
  };
  for (unsigned seed = 0; seed < 6; ++seed) {
    const Descriptor a = descriptor(seed, {}),
                     b = descriptor(seed + 50, test::random_rotation(seed));
    const auto fa = prefilter_features(basis, a, settings),
               fb = prefilter_features(basis, b, settings);
    ASSERT_EQ(fa.size(), 2u * (prefilter_max_band + 1));
    EXPECT_LE(band_energy_lower_bound(fa, fb), 1.03 * comparer.compare(a, b).d) << seed;
  }
  // Invariance: the features of a rotated descriptor are (nearly) the same.
  const auto f = prefilter_features(basis, descriptor(3, {}), settings);
  const auto g = prefilter_features(basis, descriptor(3, test::random_rotation(77)), settings);
  EXPECT_LT(band_energy_lower_bound(f, g),
            0.05 * comparer.compare(descriptor(3, {}), descriptor(90, {})).d);
}

}  // namespace
}  // namespace vp
