#pragma once
// Rotation-invariant features of a descriptor for a nearest-neighbour prefilter (e.g. a FLANN
// index): the spherical-harmonic band energies of the VMI and saliency spheres, normalized as
// registration compares them and weighted as (7.3) combines them. Since each band-energy distance
// bounds that sphere's registered distance from below, and sqrt(a^2 x^2 + b^2 y^2) <= a x + b y,
// the Euclidean distance of two feature vectors bounds the combined dissimilarity D (7.3) from
// below (for exact rotations; up to quadrature and interpolation otherwise).
#include <vector>

#include "similarity/descriptor.h"
#include "similarity/dissimilarity.h"
#include "similarity/spherical_harmonics.h"

namespace vp {

/// Bands 0..8 on the descriptor's sphere: 2 x 9 features.
constexpr int prefilter_max_band = 8;

/// The feature vector (#2 (max_band + 1)): weighted VMI band energies, then saliency band energies.
/// `basis` must be built on the descriptor's sphere.
std::vector<float> prefilter_features(const SphericalHarmonicBasis& basis,
                                      const Descriptor& descriptor,
                                      const SimilaritySettings& settings);

}  // namespace vp
