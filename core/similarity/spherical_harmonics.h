#pragma once
// Rotation-invariant features of a sphere of viewpoint values for the prefilter: the energy of each
// spherical-harmonic band, ||f_l|| (Kazhdan et al. 2003, "Rotation invariant spherical harmonic
// representation of 3D shape descriptors"). Rotations mix coefficients only within a band and keep
// its norm, so for any rotation R: sqrt(sum_l (||f_l|| - ||g_l||)^2) <= ||f - R g||, a lower bound
// of the registered distance (7.1)/(7.2). Coefficients use quadrature on the icosphere (each
// viewpoint weighted by a third of its faces' spherical areas); energies are scaled to the
// unweighted sum over viewpoints that (7.1) uses.
#include <span>
#include <vector>

#include "sphere/viewpoint_sphere.h"

namespace vp {

class SphericalHarmonicBasis {
 public:
  /// Real spherical harmonics of bands 0..max_band sampled at the viewpoints of `sphere`.
  SphericalHarmonicBasis(const ViewpointSphere& sphere, int max_band);

  int max_band() const { return max_band_; }
  std::size_t viewpoint_count() const { return weights_.size(); }

  /// #(max_band+1) band energies of the values (one per viewpoint).
  std::vector<float> band_energies(std::span<const float> values) const;

 private:
  int max_band_ = 0;
  std::vector<double> weights_;  // #N quadrature weights, sum 4 pi
  std::vector<double> basis_;    // #N x (max_band+1)^2, Y_lm at each viewpoint
};

/// Quadrature weights of the viewpoints (a third of each adjacent face's spherical area; sum 4 pi).
std::vector<double> viewpoint_area_weights(const ViewpointSphere& sphere);

/// Real spherical harmonic Y_lm (orthonormal on the unit sphere) at the unit direction (x, y, z).
double real_spherical_harmonic(int l, int m, double x, double y, double z);

/// sqrt(sum_l (a_l - b_l)^2): a lower bound of the registered L2 distance of the two spheres.
double band_energy_lower_bound(std::span<const float> a, std::span<const float> b);

}  // namespace vp
