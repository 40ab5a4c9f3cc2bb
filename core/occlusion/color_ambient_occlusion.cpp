// Colour ambient occlusion (thesis 6.2.2, eq. 6.2) and the environment image warped onto the
// sphere.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "channel/reversed_channel.h"
#include "common/error.h"
#include "occlusion/information_ambient_occlusion.h"

namespace vp {

std::vector<Rgb> color_ambient_occlusion(const ViewpointChannel& channel,
                                         std::span<const Rgb> viewpoint_colors) {
  VP_CHECK(viewpoint_colors.size() == channel.viewpoint_count());
  const std::size_t triangle_count = channel.triangle_count();

  // I_a(o,V) row by row: I(o,v) = p(v|o) log p(v|o)/p(v) = p(v|o) log p(o|v)/p(o) (Bayes).
  tbb::enumerable_thread_specific<std::vector<Rgb>> partial([&] {
    return std::vector<Rgb>(triangle_count, Rgb{0, 0, 0});
  });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, channel.viewpoint_count()),
                    [&](const auto& range) {
                      auto& sums = partial.local();
                      for (std::size_t v = range.begin(); v != range.end(); ++v) {
                        const auto triangles = channel.conditional.row_triangles(v);
                        const auto probabilities = channel.conditional.row_areas(v);
                        const Rgb& color = viewpoint_colors[v];
                        for (std::size_t k = 0; k < triangles.size(); ++k) {
                          const std::uint32_t o = triangles[k];
                          const double p_o = channel.p_o[o];
                          if (p_o <= 0) continue;
                          const double x = probabilities[k];
                          const double element = channel.p_v[v] * x / p_o * std::log2(x / p_o);
                          for (int a = 0; a < 3; ++a) sums[o][a] += element * (1.0 - color[a]);
                        }
                      }
                    });
  std::vector<Rgb> information(triangle_count, Rgb{0, 0, 0});
  partial.combine_each([&](const std::vector<Rgb>& sums) {
    for (std::size_t o = 0; o < triangle_count; ++o) {
      for (int a = 0; a < 3; ++a) information[o][a] += sums[o][a];
    }
  });

  // Map with the range of I(o,V) over the seen triangles, as the grey occlusion of 6.1 does.
  const std::vector<double> pmi = polygonal_mutual_information(channel);
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  for (std::size_t o = 0; o < triangle_count; ++o) {
    if (channel.p_o[o] <= 0) continue;
    low = std::min(low, pmi[o]);
    high = std::max(high, pmi[o]);
  }
  const double range = high > low ? high - low : 1.0;
  std::vector<Rgb> occlusion(triangle_count, Rgb{0, 0, 0});
  for (std::size_t o = 0; o < triangle_count; ++o) {
    if (channel.p_o[o] <= 0) continue;
    for (int a = 0; a < 3; ++a) {
      occlusion[o][a] = std::clamp(1.0 - (information[o][a] - low) / range, 0.0, 1.0);
    }
  }
  return occlusion;
}

std::vector<Rgb> equirectangular_viewpoint_colors(const ViewpointSphere& sphere, int width,
                                                  int height, std::span<const std::uint8_t> rgb) {
  if (width <= 0 || height <= 0 ||
      rgb.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3) {
    throw Error(ErrorCode::invalid_argument, "environment image size does not match its pixels");
  }
  const auto pixel = [&](int column, int row, int channel) {
    column = ((column % width) + width) % width;  // longitude wraps around
    row = std::clamp(row, 0, height - 1);
    const std::size_t index = (static_cast<std::size_t>(row) * width + column) * 3 + channel;
    return rgb[index] / 255.0;
  };
  std::vector<Rgb> colors(sphere.size());
  for (std::size_t v = 0; v < sphere.size(); ++v) {
    const Vec3 d = normalized(sphere.positions[v]);
    const double longitude = std::atan2(d.y, d.x);
    const double latitude = std::asin(std::clamp(d.z, -1.0, 1.0));
    const double x = (longitude + std::numbers::pi) / (2 * std::numbers::pi) * width - 0.5;
    const double y = (0.5 - latitude / std::numbers::pi) * height - 0.5;
    const int x0 = static_cast<int>(std::floor(x));
    const int y0 = static_cast<int>(std::floor(y));
    const double fx = x - x0;
    const double fy = y - y0;
    for (int a = 0; a < 3; ++a) {
      colors[v][a] = (1 - fy) * ((1 - fx) * pixel(x0, y0, a) + fx * pixel(x0 + 1, y0, a)) +
                     fy * ((1 - fx) * pixel(x0, y0 + 1, a) + fx * pixel(x0 + 1, y0 + 1, a));
    }
  }
  return colors;
}

}  // namespace vp
