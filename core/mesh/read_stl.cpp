#include "mesh/read_stl.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/error.h"
#include "mesh/parse_number.h"
#include "mesh/weld_vertices.h"

namespace vp {

namespace {

constexpr std::size_t kBinaryHeader = 84;  // 80 bytes of text, then the uint32 triangle count
constexpr std::size_t kBinaryFacet = 50;   // normal and three corners (12 floats), uint16 attribute

// STL is little-endian whatever the machine.
std::uint32_t little_endian_u32(const std::byte* p) {
  return std::to_integer<std::uint32_t>(p[0]) | std::to_integer<std::uint32_t>(p[1]) << 8 |
         std::to_integer<std::uint32_t>(p[2]) << 16 | std::to_integer<std::uint32_t>(p[3]) << 24;
}

std::uint64_t binary_size_for(std::span<const std::byte> bytes) {
  const std::uint32_t count = little_endian_u32(bytes.data() + 80);
  return kBinaryHeader + kBinaryFacet * std::uint64_t{count};
}

// Whitespace-separated words of the ASCII form, with the line each one is on.
class Words {
 public:
  explicit Words(std::string_view text) : text_(text) {}

  // The next word, or empty at the end of the text.
  std::string_view next() {
    while (position_ < text_.size() && is_space(text_[position_])) {
      if (text_[position_] == '\n') ++line_;
      ++position_;
    }
    const std::size_t start = position_;
    while (position_ < text_.size() && !is_space(text_[position_])) ++position_;
    return text_.substr(start, position_ - start);
  }
  // Skips the rest of the current line (a solid's name may hold any words).
  void skip_line() {
    while (position_ < text_.size() && text_[position_] != '\n') ++position_;
  }
  std::size_t line() const { return line_; }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
  std::string_view text_;
  std::size_t position_ = 0;
  std::size_t line_ = 1;
};

bool same_word(std::string_view word, std::string_view keyword) {
  return word.size() == keyword.size() &&
         std::equal(word.begin(), word.end(), keyword.begin(), [](char a, char b) {
           return std::tolower(static_cast<unsigned char>(a)) == b;
         });
}

bool starts_with_solid(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  return first != std::string_view::npos && same_word(text.substr(first, 5), "solid");
}

class AsciiParser {
 public:
  explicit AsciiParser(std::string_view text) : words_(text) {}

  Mesh parse() {
    Mesh mesh;
    VertexWelder welder(mesh);
    std::string_view word = words_.next();
    if (!same_word(word, "solid")) fail("expected 'solid'", word);
    // Solids follow one another until the end of the text; each ends with "endsolid".
    while (!word.empty()) {
      if (!same_word(word, "solid")) fail("expected 'solid' or the end of the file", word);
      words_.skip_line();
      for (word = words_.next(); !same_word(word, "endsolid"); word = words_.next()) {
        if (!same_word(word, "facet")) fail("expected 'facet' or 'endsolid'", word);
        read_facet(mesh, welder);
      }
      words_.skip_line();
      word = words_.next();
    }
    return mesh;
  }

 private:
  [[noreturn]] void fail(const std::string& what, std::string_view found) const {
    const std::string seen =
        found.empty() ? "the end of the file" : "'" + std::string(found.substr(0, 40)) + "'";
    throw Error(ErrorCode::bad_input,
                "STL line " + std::to_string(words_.line()) + ": " + what + ", found " + seen);
  }

  void expect(std::string_view keyword) {
    const std::string_view word = words_.next();
    if (!same_word(word, keyword)) fail("expected '" + std::string(keyword) + "'", word);
  }

  double number() {
    const std::string_view word = words_.next();
    const std::optional<double> x = parse_number(word);
    if (!x) fail("expected a number", word);
    return *x;
  }

  Vec3 point() {
    const double x = number();
    const double y = number();
    return {x, y, number()};
  }

  // After "facet": "normal n n n outer loop (vertex x y z){3,} endloop endfacet". The normal is
  // ignored: the winding says which side is outside.
  void read_facet(Mesh& mesh, VertexWelder& welder) {
    expect("normal");
    point();
    expect("outer");
    expect("loop");
    std::vector<std::uint32_t> corners;
    std::string_view word = words_.next();
    for (; same_word(word, "vertex"); word = words_.next())
      corners.push_back(welder.index_of(point()));
    if (!same_word(word, "endloop")) fail("expected 'vertex' or 'endloop'", word);
    if (corners.size() < 3) fail("a facet needs three vertices", word);
    expect("endfacet");
    for (std::size_t k = 1; k + 1 < corners.size(); ++k)
      mesh.triangles.push_back({corners[0], corners[k], corners[k + 1]});
  }

  Words words_;
};

float little_endian_float(const std::byte* p) {
  return std::bit_cast<float>(little_endian_u32(p));
}

Mesh read_binary(std::span<const std::byte> bytes) {
  if (bytes.size() < kBinaryHeader) {
    throw Error(ErrorCode::bad_input, "binary STL shorter than its 84-byte header");
  }
  const std::uint64_t expected = binary_size_for(bytes);
  if (expected != bytes.size()) {
    throw Error(ErrorCode::bad_input,
                "binary STL declares " + std::to_string((expected - kBinaryHeader) / kBinaryFacet) +
                    " triangles (" + std::to_string(expected) + " bytes) but has " +
                    std::to_string(bytes.size()) + " bytes");
  }
  const std::size_t count = (bytes.size() - kBinaryHeader) / kBinaryFacet;
  Mesh mesh;
  mesh.triangles.reserve(count);
  VertexWelder welder(mesh);
  for (std::size_t f = 0; f < count; ++f) {
    const std::byte* facet = bytes.data() + kBinaryHeader + f * kBinaryFacet;
    Triangle t{};
    for (int k = 0; k < 3; ++k) {
      const std::byte* corner = facet + 12 + 12 * k;  // after the normal
      t[k] = welder.index_of({little_endian_float(corner), little_endian_float(corner + 4),
                              little_endian_float(corner + 8)});
    }
    mesh.triangles.push_back(t);
  }
  return mesh;
}

}  // namespace

bool stl_is_ascii(std::span<const std::byte> bytes) {
  if (bytes.size() >= kBinaryHeader && binary_size_for(bytes) == bytes.size()) return false;
  return starts_with_solid(
      {reinterpret_cast<const char*>(bytes.data()), std::min<std::size_t>(bytes.size(), 4096)});
}

Mesh read_stl(std::span<const std::byte> bytes) {
  if (!stl_is_ascii(bytes)) return read_binary(bytes);
  return AsciiParser({reinterpret_cast<const char*>(bytes.data()), bytes.size()}).parse();
}

}  // namespace vp
