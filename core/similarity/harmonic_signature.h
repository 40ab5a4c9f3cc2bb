#pragma once
// What the SO(3) search compares: for each sphere of a descriptor, the real spherical-harmonic
// coefficients (bands 0..L) of the normalized sphere. Compact (float32), rotation-equivariant
// (a rotation of the model mixes coefficients within a band only) and enough for registration at
// any rotation, so the query path needs no sphere samples. Versioned binary form for the store.
#include <cstdint>
#include <span>
#include <vector>

#include "similarity/descriptor.h"
#include "similarity/scale_normalization.h"
#include "similarity/spherical_harmonic_fit.h"

namespace vp {

struct HarmonicSignature {
  int bands = 0;               ///< L
  std::size_t viewpoints = 0;  ///< #N of the descriptor (the distance scale of 7.1)
  ScaleNormalization normalization = ScaleNormalization::sphere_zscore;
  std::vector<SphereKind> kinds;    ///< distinct, in kind order
  std::vector<float> coefficients;  ///< #kinds x (L+1)^2, real, by harmonic_index

  std::size_t stride() const { return harmonic_count(bands); }
  /// Index of a kind in `kinds`, or kinds.size() when absent.
  std::size_t position(SphereKind kind) const;
  std::span<const float> sphere(std::size_t position) const {
    return std::span(coefficients).subspan(position * stride(), stride());
  }
  /// #(L+1) band norms ||f_l|| of one sphere (rotation-invariant).
  std::vector<double> band_norms(std::size_t position) const;
};

/// The signature of the descriptor's spheres `kinds` (all present in it; throws invalid_argument
/// otherwise); `fit` must be built on the descriptor's sphere.
HarmonicSignature harmonic_signature(const Descriptor& descriptor, const SphericalHarmonicFit& fit,
                                     std::span<const SphereKind> kinds,
                                     ScaleNormalization normalization);

/// Version 1: magic "VPHS", version, L, #N, normalization, #kinds, kinds, float32 coefficients,
/// FNV-1a checksum. decode throws bad_input on anything inconsistent.
std::vector<std::uint8_t> encode_signature(const HarmonicSignature& signature);
HarmonicSignature decode_signature(std::span<const std::uint8_t> bytes);

}  // namespace vp
