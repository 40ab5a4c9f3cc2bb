#pragma once
// Synthetic descriptors for scale figures, as hard to tell apart as real ones. A class is one
// smooth field per sphere (sums of Gaussian bumps, the VMI-like spheres nearly even under x -> -x
// as real VMI spheres are); a member is its class's fields seen through an arbitrary rotation of
// SO(3), plus a deformation of its own (another field, `deformation` times as strong) and noise;
// every `copy_every`-th member is a rotated copy of the member before it (the same deformation,
// another pose, fresh noise). Model i is a pure function of (seed, i), so a store of a million is
// written in parallel and any model can be made again. `deformation` is chosen so that the mean D
// within a class against between classes matches a real labelled set (bench_server --calibrate).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "similarity/descriptor.h"
#include "sphere/viewpoint_sphere.h"

namespace vp::bench {

struct SyntheticSettings {
  int level = 3;                ///< sphere level (642 viewpoints)
  std::size_t class_size = 20;  ///< models per class
  /// A member's own field against its class's: 0.638 gives furniture's mean D within a class
  /// against between classes at the default descriptor (0.750), and its median nearest same-class
  /// D against nearest other-class D (0.857 against 0.864), by bench_server --calibrate. (0.78
  /// matched the 0.864 ratio of an earlier default descriptor.)
  double deformation = 0.638;
  double noise = 0.02;         ///< per-viewpoint noise, against fields of amplitude ~1
  std::size_t copy_every = 5;  ///< every fifth member copies the one before (0: none)
  double bump_width = 0.15;    ///< Gaussian width (squared chord): the spectrum's decay
  int bumps = 8;               ///< bumps per field
  /// Log-normal spread of the bump widths between classes and between members: real spheres
  /// differ in smoothness, which is what the prefilter's band norms see.
  double spectrum_spread = 1.15;
  std::uint64_t seed = 42;
};

class SyntheticCollection {
 public:
  explicit SyntheticCollection(SyntheticSettings settings);

  const SyntheticSettings& settings() const { return settings_; }
  /// Model `i`'s descriptor: the spheres `compared` (a comparer's compared kinds) made as above,
  /// the others (kept in the record, never compared) a cheap shuffle of the first, so records
  /// have their real size at a fraction of the cost.
  Descriptor descriptor(std::size_t i, std::span<const SphereKind> compared) const;
  /// Its class, "class-<n>".
  std::string label(std::size_t i) const;
  /// The model that is model `i` in another pose (a rotated copy, or the model it copies), if
  /// any; it may lie beyond a collection cut short.
  std::optional<std::size_t> rotated_twin(std::size_t i) const;
  /// A model id as the server makes them: 16 hex digits.
  std::string id(std::size_t i) const;

 private:
  SyntheticSettings settings_;
  ViewpointSphere sphere_;
};

}  // namespace vp::bench
