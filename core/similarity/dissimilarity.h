#pragma once
// Dissimilarity of two descriptors (thesis 7.3): registered L2 distances of the VMI spheres (7.1)
// and of the saliency spheres (7.2), and their combination D = alpha D_VMI + (1 - alpha) D_saliency
// (7.3), with the two put on one scale first (the saliency sphere grows with mesh resolution).
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "similarity/descriptor.h"
#include "similarity/registration.h"

namespace vp {

enum class ScaleNormalization {
  none,             ///< the thesis's raw values (7.3)
  sphere_mean,      ///< each sphere divided by its mean value
  sphere_zscore,    ///< each sphere centred and divided by its standard deviation
  collection_mean,  ///< each distance divided by the mean of that distance over a collection
};

struct SimilaritySettings {
  RegistrationSettings registration;
  double alpha = 0.5;            ///< weight of D_VMI in (7.3)
  bool shared_rotation = false;  ///< one rotation for both descriptors (thesis: each its own)
  ScaleNormalization normalization = ScaleNormalization::sphere_zscore;
  double collection_scale_vmi = 1;       ///< collection_mean: mean D_VMI of the collection
  double collection_scale_saliency = 1;  ///< collection_mean: mean D_saliency of the collection
};

struct Dissimilarity {
  double d = 0;           ///< combined, eq. (7.3), on the normalized scale
  double d_vmi = 0;       ///< eq. (7.1) (on the normalized scale when the spheres are normalized)
  double d_saliency = 0;  ///< eq. (7.2)
  Registration vmi;       ///< best rotation of the VMI spheres
  Registration saliency;  ///< best rotation of the saliency spheres (equal to vmi when shared)
};

/// A sphere as registration compares it under `normalization` (sphere_* rescale; others copy).
std::vector<float> normalized_sphere(std::span<const float> values,
                                     ScaleNormalization normalization);

/// Compares descriptors with one shared plan; immutable and safe to use from many threads.
class Comparer {
 public:
  Comparer(int sphere_level, const SimilaritySettings& settings);

  /// D(fixed, floating): the floating descriptor is rotated onto the fixed one.
  Dissimilarity compare(const Descriptor& fixed, const Descriptor& floating) const;

  const SimilaritySettings& settings() const { return settings_; }
  const RegistrationPlan& plan() const { return *plan_; }

 private:
  SimilaritySettings settings_;
  std::shared_ptr<const RegistrationPlan> plan_;
};

/// #M x #M matrices of a collection (row i = fixed model i); symmetric, zero diagonal.
struct DissimilarityMatrices {
  std::vector<std::vector<double>> d, d_vmi, d_saliency;
};

/// Called with (pairs done, total pairs) from worker threads.
using PairProgress = std::function<void(std::size_t, std::size_t)>;

/// Registers every pair once (i < j, mirrored to j > i) on `threads` threads (0: all cores). With
/// collection_mean, the scales are the means of the off-diagonal distances of this collection.
DissimilarityMatrices dissimilarity_matrices(const Comparer& comparer,
                                             std::span<const Descriptor> descriptors,
                                             unsigned threads = 0,
                                             const PairProgress& progress = {});

/// Combined matrix (7.3) from the two distance matrices with the collection_mean normalization.
std::vector<std::vector<double>> combine_by_collection_mean(
    const std::vector<std::vector<double>>& d_vmi,
    const std::vector<std::vector<double>>& d_saliency, double alpha);

}  // namespace vp
