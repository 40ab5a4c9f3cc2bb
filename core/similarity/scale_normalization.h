#pragma once
// Putting every sphere on one scale before registration: the spheres of different measures, and
// the saliency sphere of meshes of different resolutions, do not live on one scale (thesis 7.1), so
// the raw sum (7.3) is dominated by the largest.
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace vp {

enum class ScaleNormalization {
  none,             ///< the thesis's raw values (7.3)
  sphere_mean,      ///< each sphere divided by its mean value
  sphere_zscore,    ///< each sphere centred and divided by its standard deviation
  collection_mean,  ///< each distance divided by the mean of that distance over a collection
};

/// "none", "sphere_mean", "sphere_zscore", "collection_mean".
const char* to_string(ScaleNormalization normalization);
std::optional<ScaleNormalization> scale_normalization_from_name(std::string_view name);

/// A sphere of samples as the thesis grid compares it (sphere_* rescale; the others copy).
std::vector<float> normalized_sphere(std::span<const float> values,
                                     ScaleNormalization normalization);

/// The same in harmonic space (real coefficients, index l^2 + l + m): sphere_mean divides by the
/// mean c_00 / sqrt(4 pi); sphere_zscore drops c_00 and scales the rest to unit variance over the
/// sphere (sum of squares 4 pi). Exactly rotation-invariant, unlike sample statistics.
void normalize_coefficients(std::span<double> real, ScaleNormalization normalization);

}  // namespace vp
