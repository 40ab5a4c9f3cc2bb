#pragma once
// Dissimilarity of two descriptors (thesis 7.3, generalized to named spheres): each sphere put on
// one scale, registered, and the distances combined by weights.
//
// The default search registers all of SO(3) on the spheres' harmonic expansions, symmetric by
// construction (the pair is compared in a canonical order). With one rotation shared by every
// sphere (the default) the distances combine quadratically, D = sqrt(sum_s w_s D_s^2) at the
// rotation minimizing it: the registered L2 distance of the weighted stacked spheres. With each
// sphere on its own rotation (as the thesis) they add up, D = sum_s w_s D_s (7.3; with the weights
// alpha and 1 - alpha on VMI and saliency it is the thesis's form). The thesis's grid
// (`RotationSearch::thesis_grid`) registers the samples by nearest or barycentric lookups.
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "similarity/descriptor.h"
#include "similarity/harmonic_signature.h"
#include "similarity/registration.h"
#include "similarity/scale_normalization.h"
#include "similarity/so3_correlation.h"

namespace vp {

struct SphereWeight {
  SphereKind kind = SphereKind::vmi;
  double weight = 1;  ///< w_s >= 0
  double scale = 1;   ///< collection_mean: D_s is divided by it (the collection's mean D_s)
};

/// The thesis's combination (7.3): alpha on the VMI sphere, 1 - alpha on the saliency sphere.
std::vector<SphereWeight> thesis_weights(double alpha);
/// The default fused descriptor: the spheres and weights chosen by cross-validation (README).
std::vector<SphereWeight> default_sphere_weights();
/// The default harmonic bands for a sphere level (capped by what the sphere determines).
int default_harmonic_bands(int sphere_level);

struct SimilaritySettings {
  RegistrationSettings registration;
  std::vector<SphereWeight> weights = default_sphere_weights();
  ScaleNormalization normalization = ScaleNormalization::sphere_zscore;
  int bands = 0;  ///< harmonic bands of the SO(3) search; 0: the default
  /// One rotation for every sphere (quadratic combination) or each its own (sum, the default:
  /// it ranks better, README). The thesis grid shares one only for its two spheres.
  bool shared_rotation = false;
};

/// The settings of the thesis's experiment (7.2, 7.3): its grid, each sphere on its own rotation,
/// alpha on VMI and 1 - alpha on saliency, raw values.
SimilaritySettings thesis_similarity_settings(double alpha = 0.5);

struct SphereDistance {
  SphereKind kind = SphereKind::vmi;
  double distance = 0;        ///< L2 distance of this sphere at its rotation, eq. (7.1)/(7.2)
  Registration registration;  ///< the rotation (shared by all under the SO(3) search)
};

struct Dissimilarity {
  double d = 0;                         ///< combined (7.3), on the normalized scale
  std::vector<SphereDistance> spheres;  ///< every compared sphere, in kind order
  Matrix3 rotation;                     ///< R turning the floating model onto the fixed one
  GridRotation nearest;                 ///< its thesis grid parameters (thesis grid only)
  double d_vmi = 0;                     ///< the VMI sphere's distance (7.1)
  double d_saliency = 0;                ///< the saliency sphere's distance (7.2)

  const SphereDistance* find(SphereKind kind) const;
};

/// Lower bounds of each sphere's registered distance D_s (by SphereKind; 0 where none is known),
/// e.g. from a prefilter, for a comparison allowed to stop once D is out of reach.
using SphereFloors = std::array<double, all_sphere_kinds.size()>;

/// Where a sphere's registration may start instead of searching all of SO(3): the rotation a
/// cheaper search found (e.g. the maximum of the low bands alone), of the mirrored floating
/// sphere or not. By SphereKind, as SphereFloors; `known` false where none was found.
struct RotationStart {
  EulerZyz angles;
  bool mirrored = false;
  bool known = false;
};
using SphereStarts = std::array<RotationStart, all_sphere_kinds.size()>;

/// Compares descriptors with plans built once; immutable, cheap to copy, safe from many threads.
class Comparer {
 public:
  Comparer(int sphere_level, const SimilaritySettings& settings);

  const SimilaritySettings& settings() const { return settings_; }
  int sphere_level() const { return level_; }
  std::size_t viewpoint_count() const { return viewpoints_; }
  int bands() const { return bands_; }
  /// The spheres a comparison reports: the weighted ones and the thesis's two, in kind order.
  const std::vector<SphereKind>& compared_kinds() const { return kinds_; }

  /// D(fixed, floating); `rotation` turns the floating descriptor onto the fixed one. Throws
  /// invalid_argument when a descriptor lacks a compared sphere or has another sphere size.
  Dissimilarity compare(const Descriptor& fixed, const Descriptor& floating) const;

  /// The harmonic signature the SO(3) search compares (computed once per model).
  HarmonicSignature signature(const Descriptor& descriptor) const;
  /// Names what a signature depends on (bands, normalization, spheres): a stored signature of
  /// another key must be made again from its descriptor.
  std::string signature_key() const;
  /// The SO(3) search on signatures (from `signature`, or stored); throws invalid_argument for a
  /// signature of other bands, sphere size, normalization or spheres. `exhaustive` replaces the
  /// fast search by brute force over a dense grid (the reference it is checked against; slow).
  Dissimilarity compare(const HarmonicSignature& fixed, const HarmonicSignature& floating,
                        bool exhaustive = false) const;

  /// compare(fixed, floating) unless D is at least `enough`: with each sphere on its own rotation
  /// the weighted spheres are registered heaviest first, and once those registered plus the
  /// `floors` of the others exceed `enough` it stops (nullopt). A search that only keeps what is
  /// below its k-th best uses it to leave most of a loser's registration undone.
  std::optional<Dissimilarity> compare_unless(const HarmonicSignature& fixed,
                                              const HarmonicSignature& floating, double enough,
                                              const SphereFloors& floors) const;

  /// As compare_unless, but each sphere's rotation is Newton's method on all bands from its start
  /// (a sphere without one from the heaviest sphere's; the grid search when none is known; the
  /// heaviest sphere's start for a shared rotation), in the order given (fixed, floating): no
  /// grid, a fraction of the cost. D of the rotations reached, so at least what compare finds
  /// when it finds the global maximum, and equal when the starts lie in the basins compare finds:
  /// an estimate to rank candidates by before registering the best of them (D alone: the
  /// unweighted spheres are not registered).
  std::optional<double> refine_unless(const HarmonicSignature& fixed,
                                      const HarmonicSignature& floating, const SphereStarts& starts,
                                      double enough, const SphereFloors& floors) const;

  /// Rotation-invariant features (weighted band norms, band 2 by its tensor's eigenvalues:
  /// band_invariants.h), one block per weighted sphere, with ||features(a) - features(b)|| <=
  /// D(a, b) for the SO(3) search (and the tighter bound of feature_block): a lower bound, so a
  /// prefilter can prune candidates exactly.
  std::vector<float> features(const HarmonicSignature& signature) const;
  /// Floats per sphere of `features` when each sphere takes its own rotation: D = sum_s w_s D_s
  /// is then at least the sum over those blocks of their Euclidean distances, a tighter bound than
  /// the rows' (the prefilter's distance, index/feature_distance.h). 0 with a shared rotation,
  /// whose bound is the rows' Euclidean distance (one block).
  std::size_t feature_block() const;

 private:
  Dissimilarity compare_on_grid(const Descriptor& fixed, const Descriptor& floating) const;
  void check_signature(const HarmonicSignature& signature) const;
  enum class Search { fast, exhaustive, from_starts };
  std::optional<Dissimilarity> compare_signatures(const HarmonicSignature& a,
                                                  const HarmonicSignature& b, Search search,
                                                  double enough, const SphereFloors* floors,
                                                  const SphereStarts* starts = nullptr) const;

  SimilaritySettings settings_;
  int level_ = 0;
  std::size_t viewpoints_ = 0;
  int bands_ = 0;
  std::vector<SphereKind> kinds_;
  std::vector<std::size_t> heaviest_first_;       // indices of the weighted kinds_, heaviest first
  std::shared_ptr<const RegistrationPlan> plan_;  // thesis grid
  std::shared_ptr<const SphericalHarmonicFit> fit_;    // SO(3)
  std::shared_ptr<const So3Correlation> correlation_;  // SO(3)
};

/// #M x #M matrices of a collection (row i = fixed model i); symmetric, zero diagonal.
using DistanceMatrix = std::vector<std::vector<double>>;
struct DissimilarityMatrices {
  DistanceMatrix d;
  std::vector<std::pair<SphereKind, DistanceMatrix>> spheres;  ///< each compared sphere's D_s
  const DistanceMatrix& sphere(SphereKind kind) const;
};

/// Called with (pairs done, total pairs) from worker threads.
using PairProgress = std::function<void(std::size_t, std::size_t)>;

/// Registers every pair once (i < j, mirrored to j > i) on `threads` threads (0: all cores). With
/// collection_mean, each sphere's scale is the mean of its off-diagonal distances here.
DissimilarityMatrices dissimilarity_matrices(const Comparer& comparer,
                                             std::span<const Descriptor> descriptors,
                                             unsigned threads = 0,
                                             const PairProgress& progress = {});

/// The combined matrix of per-sphere matrices under `weights` with the rotations kept: exactly the
/// comparer's D when each sphere has its own rotation (a sum); with a shared rotation
/// (quadratic) an upper bound of what registering again with these weights gives.
DistanceMatrix combine_distances(const DissimilarityMatrices& matrices,
                                 std::span<const SphereWeight> weights, bool shared_rotation);

}  // namespace vp
