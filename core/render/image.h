#pragma once
// An 8-bit RGB raster, row-major from the top row.
#include <cstdint>
#include <vector>

#include "common/rgb8.h"

namespace vp {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< width*height*3 bytes

  Image() = default;
  Image(int w, int h, Rgb8 fill = {255, 255, 255});
  Rgb8 at(int x, int y) const;
  void set(int x, int y, Rgb8 color);
};

/// Copies `source` into `target` with its top-left corner at (x, y), clipped to `target`.
void blit(Image& target, const Image& source, int x, int y);

}  // namespace vp
