// PNG through libpng's simplified API (png_image), which handles every colour type and bit depth.
#include "render/png.h"

#include <png.h>

#include <fstream>
#include <iterator>

#include "common/error.h"

namespace vp {

std::vector<std::uint8_t> encode_png(const Image& image) {
  VP_CHECK(image.width > 0 && image.height > 0 &&
           image.rgb.size() == static_cast<std::size_t>(image.width) * image.height * 3);
  png_image header{};
  header.version = PNG_IMAGE_VERSION;
  header.width = static_cast<png_uint_32>(image.width);
  header.height = static_cast<png_uint_32>(image.height);
  header.format = PNG_FORMAT_RGB;
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&header, nullptr, &size, 0, image.rgb.data(), 0, nullptr)) {
    throw Error(ErrorCode::internal, std::string("PNG encoding failed: ") + header.message);
  }
  std::vector<std::uint8_t> bytes(size);
  if (!png_image_write_to_memory(&header, bytes.data(), &size, 0, image.rgb.data(), 0, nullptr)) {
    throw Error(ErrorCode::internal, std::string("PNG encoding failed: ") + header.message);
  }
  bytes.resize(size);
  return bytes;
}

Image decode_png(std::span<const std::uint8_t> bytes) {
  png_image header{};
  header.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&header, bytes.data(), bytes.size())) {
    throw Error(ErrorCode::bad_input, std::string("not a readable PNG: ") + header.message);
  }
  constexpr png_uint_32 max_side = 1 << 14;
  if (header.width == 0 || header.height == 0 || header.width > max_side ||
      header.height > max_side) {
    png_image_free(&header);
    throw Error(ErrorCode::too_large, "PNG larger than 16384 pixels on a side");
  }
  header.format = PNG_FORMAT_RGB;
  Image image(static_cast<int>(header.width), static_cast<int>(header.height));
  const png_color white{255, 255, 255};
  if (!png_image_finish_read(&header, &white, image.rgb.data(), 0, nullptr)) {
    throw Error(ErrorCode::bad_input, std::string("PNG decoding failed: ") + header.message);
  }
  return image;
}

void write_png(const Image& image, const std::filesystem::path& path) {
  const std::vector<std::uint8_t> bytes = encode_png(image);
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  if (!out) throw Error(ErrorCode::bad_input, "cannot write " + path.string());
}

Image read_png(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCode::bad_input, "cannot read " + path.string());
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  return decode_png(bytes);
}

}  // namespace vp
