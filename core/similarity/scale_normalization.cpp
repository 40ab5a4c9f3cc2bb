#include "similarity/scale_normalization.h"

#include <cmath>
#include <numbers>
#include <numeric>

namespace vp {

const char* to_string(ScaleNormalization n) {
  switch (n) {
    case ScaleNormalization::none:
      return "none";
    case ScaleNormalization::sphere_mean:
      return "sphere_mean";
    case ScaleNormalization::sphere_zscore:
      return "sphere_zscore";
    case ScaleNormalization::collection_mean:
      return "collection_mean";
  }
  return "none";
}

std::optional<ScaleNormalization> scale_normalization_from_name(std::string_view name) {
  for (auto n : {ScaleNormalization::none, ScaleNormalization::sphere_mean,
                 ScaleNormalization::sphere_zscore, ScaleNormalization::collection_mean}) {
    if (name == to_string(n)) return n;
  }
  return std::nullopt;
}

std::vector<float> normalized_sphere(std::span<const float> values,
                                     ScaleNormalization normalization) {
  std::vector<float> out(values.begin(), values.end());
  if (out.empty()) return out;
  const double n = static_cast<double>(out.size());
  const double mean = std::accumulate(out.begin(), out.end(), 0.0) / n;
  if (normalization == ScaleNormalization::sphere_mean) {
    // A sphere of zeros (a model no viewpoint tells apart) stays zero.
    if (std::abs(mean) > 0) {
      for (auto& v : out) v = static_cast<float>(v / mean);
    }
  } else if (normalization == ScaleNormalization::sphere_zscore) {
    double variance = 0;
    for (float v : out) variance += (v - mean) * (v - mean);
    const double deviation = std::sqrt(variance / n);
    for (auto& v : out) v = static_cast<float>(deviation > 0 ? (v - mean) / deviation : 0.0);
  }
  return out;
}

void normalize_coefficients(std::span<double> real, ScaleNormalization normalization) {
  if (real.empty()) return;
  const double four_pi = 4 * std::numbers::pi;
  if (normalization == ScaleNormalization::sphere_mean) {
    const double mean = real[0] / std::sqrt(four_pi);  // Y_00 = 1 / sqrt(4 pi)
    if (std::abs(mean) > 0) {
      for (auto& c : real) c /= mean;
    }
  } else if (normalization == ScaleNormalization::sphere_zscore) {
    real[0] = 0;
    double energy = 0;
    for (double c : real) energy += c * c;
    const double scale = energy > 0 ? std::sqrt(four_pi / energy) : 0.0;
    for (auto& c : real) c *= scale;
  }
}

}  // namespace vp
