#pragma once
// Harmonic signatures of synthetic descriptors in classes, for the query path's tests.
#include "similarity/dissimilarity.h"
#include "similarity/synthetic_spheres.h"
#include "sphere/viewpoint_sphere.h"

namespace vp::test {

// Descriptors in classes: each member its class's spheres turned by a random rotation, plus a
// smooth deformation of its own.
struct Collection {
  Comparer comparer;
  ViewpointSphere sphere;

  explicit Collection(const SimilaritySettings& settings = {})
      : comparer(2, settings), sphere(make_viewpoint_sphere(2)) {}

  HarmonicSignature member(unsigned cls, unsigned seed) const {
    const Matrix3 r = random_rotation(seed + 77);
    Descriptor base = synthetic_descriptor(sphere, 1000 * cls, r);
    const Descriptor wobble = synthetic_descriptor(sphere, seed + 5, r);
    for (SphereKind kind : all_sphere_kinds) {
      std::vector<float> v(base.sphere(kind).begin(), base.sphere(kind).end());
      const auto w = wobble.sphere(kind);
      for (std::size_t i = 0; i < v.size(); ++i) v[i] += 0.4f * w[i];
      base.set(kind, std::move(v));
    }
    return comparer.signature(base);
  }
};

}  // namespace vp::test
