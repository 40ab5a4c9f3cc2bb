#pragma once
// PNG encoding and decoding (libpng), in memory and on disk. Errors throw vp::Error.
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "render/image.h"

namespace vp {

/// The image as PNG bytes (8-bit RGB).
std::vector<std::uint8_t> encode_png(const Image& image);
/// Decodes PNG bytes of any colour type to 8-bit RGB (alpha composited on white). Throws bad_input.
Image decode_png(std::span<const std::uint8_t> bytes);
/// Writes the image as a PNG file.
void write_png(const Image& image, const std::filesystem::path& path);
/// Reads a PNG file.
Image read_png(const std::filesystem::path& path);

}  // namespace vp
