#include "render/image.h"

#include <algorithm>

#include "common/error.h"

namespace vp {

Image::Image(int w, int h, Rgb8 fill) : width(w), height(h) {
  VP_CHECK(w >= 0 && h >= 0);
  rgb.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
  for (std::size_t i = 0; i < rgb.size(); i += 3)
    std::copy(fill.begin(), fill.end(), rgb.begin() + i);
}

Rgb8 Image::at(int x, int y) const {
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

void Image::set(int x, int y, Rgb8 color) {
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
  rgb[i] = color[0];
  rgb[i + 1] = color[1];
  rgb[i + 2] = color[2];
}

void blit(Image& target, const Image& source, int x, int y) {
  for (int row = std::max(0, -y); row < source.height && row + y < target.height; ++row) {
    for (int column = std::max(0, -x); column < source.width && column + x < target.width;
         ++column) {
      target.set(column + x, row + y, source.at(column, row));
    }
  }
}

}  // namespace vp
