#pragma once
// Colour maps for scalar fields.
#include <cstddef>
#include <span>
#include <vector>

#include "render/image.h"

namespace vp {

enum class ColorMap {
  rainbow,  ///< blue (0) -> cyan -> green -> yellow -> red (1), as the thesis's figures
  grey,     ///< black (0) -> white (1), for occlusion maps
};

/// The colour of t in [0,1] (clamped).
Rgb8 map_color(ColorMap map, double t);

/// Values rescaled to [0,1] by their finite minimum and maximum (0.5 everywhere when constant).
std::vector<double> normalize_range(std::span<const double> values);

/// Values rescaled to [0,1] between their `tail` and 1 - `tail` quantiles and clamped, so that a
/// few outliers (e.g. triangles seen from one viewpoint) do not wash a picture out; tail 0 is
/// normalize_range.
std::vector<double> normalize_quantiles(std::span<const double> values, double tail);

}  // namespace vp
