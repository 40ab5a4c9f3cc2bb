#include "render/color_map.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace vp {

Rgb8 map_color(ColorMap map, double t) {
  t = std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : 0.0;
  if (map == ColorMap::grey) {
    const auto g = static_cast<std::uint8_t>(std::lround(255 * t));
    return {g, g, g};
  }
  static constexpr std::array<std::array<double, 3>, 5> stops{
      {{0, 0, 1}, {0, 1, 1}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}};
  const double x = t * (stops.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(x), stops.size() - 2);
  const double f = x - static_cast<double>(i);
  Rgb8 color;
  for (int c = 0; c < 3; ++c) {
    color[c] =
        static_cast<std::uint8_t>(std::lround(255 * ((1 - f) * stops[i][c] + f * stops[i + 1][c])));
  }
  return color;
}

std::vector<double> normalize_range(std::span<const double> values) {
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  for (const double v : values) {
    if (!std::isfinite(v)) continue;
    low = std::min(low, v);
    high = std::max(high, v);
  }
  std::vector<double> t(values.size(), 0.5);
  if (!(high > low)) return t;
  for (std::size_t i = 0; i < values.size(); ++i) t[i] = (values[i] - low) / (high - low);
  return t;
}

std::vector<double> normalize_quantiles(std::span<const double> values, double tail) {
  std::vector<double> finite;
  finite.reserve(values.size());
  for (const double v : values) {
    if (std::isfinite(v)) finite.push_back(v);
  }
  std::vector<double> t(values.size(), 0.5);
  if (finite.empty()) return t;
  const auto at = [&](double q) {
    const auto k =
        static_cast<std::size_t>(std::lround(q * static_cast<double>(finite.size() - 1)));
    std::nth_element(finite.begin(), finite.begin() + static_cast<std::ptrdiff_t>(k), finite.end());
    return finite[k];
  };
  const double low = at(std::clamp(tail, 0.0, 0.5));
  const double high = at(1 - std::clamp(tail, 0.0, 0.5));
  if (!(high > low)) return normalize_range(values);
  for (std::size_t i = 0; i < values.size(); ++i) {
    t[i] = std::clamp((values[i] - low) / (high - low), 0.0, 1.0);
  }
  return t;
}

}  // namespace vp
