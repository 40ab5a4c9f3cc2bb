#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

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

}  // namespace
}  // namespace vp
