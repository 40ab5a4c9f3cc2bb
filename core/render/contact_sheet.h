#pragma once
// Several pictures laid out in a grid.
#include <span>

#include "render/image.h"

namespace vp {

/// The images (all of one size) in rows of `columns`, separated by `margin` pixels of `background`.
Image contact_sheet(std::span<const Image> images, int columns, int margin = 8,
                    Rgb8 background = {255, 255, 255});

}  // namespace vp
