#include "mesh/read_ply.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "common/error.h"
#include "mesh/parse_number.h"

namespace vp {

namespace {

enum class Encoding { ascii, little_endian, big_endian };
enum class Scalar { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

struct Property {
  std::string name;
  Scalar type = Scalar::float32;
  bool is_list = false;
  Scalar count_type = Scalar::uint8;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

[[noreturn]] void fail(const std::string& why) {
  throw Error(ErrorCode::bad_input, "PLY: " + why);
}

Scalar scalar_named(const std::string& name) {
  if (name == "char" || name == "int8") return Scalar::int8;
  if (name == "uchar" || name == "uint8") return Scalar::uint8;
  if (name == "short" || name == "int16") return Scalar::int16;
  if (name == "ushort" || name == "uint16") return Scalar::uint16;
  if (name == "int" || name == "int32") return Scalar::int32;
  if (name == "uint" || name == "uint32") return Scalar::uint32;
  if (name == "float" || name == "float32") return Scalar::float32;
  if (name == "double" || name == "float64") return Scalar::float64;
  fail("unknown property type '" + name + "'");
}

std::size_t size_of(Scalar s) {
  switch (s) {
    case Scalar::int8:
    case Scalar::uint8:
      return 1;
    case Scalar::int16:
    case Scalar::uint16:
      return 2;
    case Scalar::int32:
    case Scalar::uint32:
    case Scalar::float32:
      return 4;
    case Scalar::float64:
      return 8;
  }
  return 1;
}

// Reads values one at a time from the body, in either encoding, never past the end.
class BodyReader {
 public:
  BodyReader(std::span<const std::byte> body, Encoding encoding)
      : body_(body), encoding_(encoding) {}

  double read(Scalar type) {
    if (encoding_ == Encoding::ascii) return read_ascii();
    const std::size_t n = size_of(type);
    if (position_ + n > body_.size()) fail("file ends inside the data (truncated)");
    unsigned char raw[8];
    std::memcpy(raw, body_.data() + position_, n);
    position_ += n;
    const bool swap =
        (encoding_ == Encoding::big_endian) == (std::endian::native == std::endian::little);
    if (swap) std::reverse(raw, raw + n);
    switch (type) {
      case Scalar::int8:
        return static_cast<std::int8_t>(raw[0]);
      case Scalar::uint8:
        return raw[0];
      case Scalar::int16:
        return load<std::int16_t>(raw);
      case Scalar::uint16:
        return load<std::uint16_t>(raw);
      case Scalar::int32:
        return load<std::int32_t>(raw);
      case Scalar::uint32:
        return load<std::uint32_t>(raw);
      case Scalar::float32:
        return load<float>(raw);
      case Scalar::float64:
        return load<double>(raw);
    }
    return 0;
  }

 private:
  template <typename T>
  static double load(const unsigned char* raw) {
    T value;
    std::memcpy(&value, raw, sizeof(T));
    return static_cast<double>(value);
  }

  double read_ascii() {
    const char* data = reinterpret_cast<const char*>(body_.data());
    while (position_ < body_.size() && std::isspace(static_cast<unsigned char>(data[position_])))
      ++position_;
    if (position_ >= body_.size()) fail("file ends inside the data (truncated)");
    std::size_t end = position_;
    while (end < body_.size() && !std::isspace(static_cast<unsigned char>(data[end]))) ++end;
    const std::string_view token(data + position_, end - position_);
    position_ = end;
    const std::optional<double> value = parse_number(token);
    if (!value) fail("'" + std::string(token) + "' is not a number");
    return *value;
  }

  std::span<const std::byte> body_;
  Encoding encoding_;
  std::size_t position_ = 0;
};

struct Header {
  Encoding encoding = Encoding::ascii;
  std::vector<Element> elements;
  std::size_t body_offset = 0;
};

Header parse_header(std::span<const std::byte> bytes) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()),
                              std::min<std::size_t>(bytes.size(), 1 << 16));
  if (text.substr(0, 3) != "ply") fail("missing 'ply' magic");
  const auto end = text.find("end_header");
  if (end == std::string_view::npos) fail("header has no end_header");
  std::size_t body = end + std::string_view("end_header").size();
  if (body < text.size() && text[body] == '\r') ++body;
  if (body < text.size() && text[body] == '\n') ++body;
  Header header;
  header.body_offset = body;
  std::istringstream lines{std::string(text.substr(0, end))};
  std::string line;
  bool has_format = false;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format") {
      std::string encoding;
      words >> encoding;
      if (encoding == "ascii")
        header.encoding = Encoding::ascii;
      else if (encoding == "binary_little_endian")
        header.encoding = Encoding::little_endian;
      else if (encoding == "binary_big_endian")
        header.encoding = Encoding::big_endian;
      else
        fail("unknown format '" + encoding + "'");
      has_format = true;
    } else if (keyword == "element") {
      Element e;
      long long count = -1;
      words >> e.name >> count;
      if (!words || count < 0) fail("bad element line '" + line + "'");
      e.count = static_cast<std::uint64_t>(count);
      header.elements.push_back(e);
    } else if (keyword == "property") {
      if (header.elements.empty()) fail("property before any element");
      Property p;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type >> p.name;
        p.is_list = true;
        p.count_type = scalar_named(count_type);
        p.type = scalar_named(item_type);
      } else {
        p.type = scalar_named(type);
        words >> p.name;
      }
      if (p.name.empty()) fail("bad property line '" + line + "'");
      header.elements.back().properties.push_back(p);
    }
  }
  if (!has_format) fail("header has no format line");
  return header;
}

// Adds a triangle strip's triangles, alternating orientation; -1 restarts the strip.
void add_strip(const std::vector<std::int64_t>& strip, Mesh& mesh) {
  std::size_t start = 0;
  for (std::size_t i = 0; i < strip.size(); ++i) {
    if (strip[i] < 0) {
      start = i + 1;
      continue;
    }
    const std::size_t k = i - start;
    if (k < 2) continue;
    const auto a = static_cast<std::uint32_t>(strip[i - 2]),
               b = static_cast<std::uint32_t>(strip[i - 1]),
               c = static_cast<std::uint32_t>(strip[i]);
    if (k % 2 == 0) {
      mesh.triangles.push_back({a, b, c});
    } else {
      mesh.triangles.push_back({b, a, c});
    }
  }
}

}  // namespace

std::vector<PlyElementExtent> ply_element_extents(std::span<const std::byte> bytes) {
  const Header header = parse_header(bytes);
  std::vector<PlyElementExtent> extents;
  for (const Element& e : header.elements) {
    PlyElementExtent extent{e.name, e.count, 0};
    for (const Property& p : e.properties) {
      const Scalar first = p.is_list ? p.count_type : p.type;  // a list may be empty
      extent.min_bytes += header.encoding == Encoding::ascii ? 2 : size_of(first);
    }
    extents.push_back(extent);
  }
  return extents;
}

Mesh read_ply(std::span<const std::byte> bytes) {
  const Header header = parse_header(bytes);
  BodyReader reader(bytes.subspan(header.body_offset), header.encoding);
  Mesh mesh;
  std::uint64_t vertex_count = 0;
  for (const Element& e : header.elements) {
    int x = -1, y = -1, z = -1, indices = -1;
    for (int i = 0; i < static_cast<int>(e.properties.size()); ++i) {
      const auto& name = e.properties[i].name;
      if (name == "x") x = i;
      if (name == "y") y = i;
      if (name == "z") z = i;
      if ((name == "vertex_indices" || name == "vertex_index") && e.properties[i].is_list)
        indices = i;
    }
    // An element without properties has no bytes: nothing to read, whatever its count says.
    if (e.properties.empty()) continue;
    const bool is_vertex = e.name == "vertex";
    if (is_vertex) {
      if (x < 0 || y < 0 || z < 0) fail("vertex element lacks x, y or z");
      vertex_count = e.count;
      // Every property takes at least a byte: reserve no more items than the body can hold.
      const std::uint64_t body_bytes = bytes.size() - header.body_offset;
      mesh.vertices.reserve(std::min<std::uint64_t>(e.count, body_bytes / e.properties.size()));
    }
    const bool is_face = e.name == "face" && indices >= 0;
    const bool is_strip = e.name == "tristrips" && indices >= 0;
    std::vector<std::int64_t> list;
    for (std::uint64_t item = 0; item < e.count; ++item) {
      double xyz[3] = {0, 0, 0};
      for (int i = 0; i < static_cast<int>(e.properties.size()); ++i) {
        const Property& p = e.properties[i];
        if (!p.is_list) {
          const double value = reader.read(p.type);
          if (i == x) xyz[0] = value;
          if (i == y) xyz[1] = value;
          if (i == z) xyz[2] = value;
          continue;
        }
        const double n = reader.read(p.count_type);
        if (!(n >= 0) || n > 1e9) fail("bad list length in element '" + e.name + "'");
        list.clear();
        for (std::uint64_t k = 0; k < static_cast<std::uint64_t>(n); ++k) {
          const double index = reader.read(p.type);
          if (i == indices) {
            // Range first: converting an out-of-range double to an integer is undefined.
            const bool in_range = (index >= 0 && index < static_cast<double>(vertex_count)) ||
                                  (is_strip && index == -1);
            if (!in_range || index != std::floor(index)) {
              fail("vertex index " + std::to_string(index) + " out of range (" +
                   std::to_string(vertex_count) + " vertices)");
            }
            list.push_back(static_cast<std::int64_t>(index));
          }
        }
        if (i != indices) continue;
        if (is_face) {
          for (std::size_t k = 1; k + 1 < list.size(); ++k) {
            mesh.triangles.push_back({static_cast<std::uint32_t>(list[0]),
                                      static_cast<std::uint32_t>(list[k]),
                                      static_cast<std::uint32_t>(list[k + 1])});
          }
        } else if (is_strip) {
          add_strip(list, mesh);
        }
      }
      if (is_vertex) mesh.vertices.push_back({xyz[0], xyz[1], xyz[2]});
    }
  }
  return mesh;
}

}  // namespace vp
