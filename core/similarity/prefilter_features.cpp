#include "similarity/prefilter_features.h"

#include "common/error.h"

namespace vp {

std::vector<float> prefilter_features(const SphericalHarmonicBasis& basis,
                                      const Descriptor& descriptor,
                                      const SimilaritySettings& settings) {
  if (basis.viewpoint_count() != descriptor.viewpoint_count()) {
    throw Error(ErrorCode::invalid_argument, "prefilter: basis and descriptor spheres differ");
  }
  const bool by_collection = settings.normalization == ScaleNormalization::collection_mean;
  const double weight_vmi = settings.alpha / (by_collection ? settings.collection_scale_vmi : 1.0);
  const double weight_saliency =
      (1 - settings.alpha) / (by_collection ? settings.collection_scale_saliency : 1.0);
  std::vector<float> features;
  for (float e : basis.band_energies(normalized_sphere(descriptor.vmi, settings.normalization))) {
    features.push_back(static_cast<float>(weight_vmi * e));
  }
  for (float e :
       basis.band_energies(normalized_sphere(descriptor.saliency, settings.normalization))) {
    features.push_back(static_cast<float>(weight_saliency * e));
  }
  return features;
}

}  // namespace vp
