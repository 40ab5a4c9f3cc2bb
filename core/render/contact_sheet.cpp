#include "render/contact_sheet.h"

#include <algorithm>

#include "common/error.h"

namespace vp {

Image contact_sheet(std::span<const Image> images, int columns, int margin, Rgb8 background) {
  VP_CHECK(!images.empty() && columns > 0 && margin >= 0);
  const int w = images[0].width;
  const int h = images[0].height;
  const int count = static_cast<int>(images.size());
  const int cols = std::min(columns, count);
  const int rows = (count + cols - 1) / cols;
  Image sheet(cols * w + (cols + 1) * margin, rows * h + (rows + 1) * margin, background);
  for (int i = 0; i < count; ++i) {
    VP_CHECK(images[i].width == w && images[i].height == h);
    blit(sheet, images[i], margin + (i % cols) * (w + margin), margin + (i / cols) * (h + margin));
  }
  return sheet;
}

}  // namespace vp
