#include "mesh/mesh_header_checks.h"

#include <cstdint>
#include <cstring>
#include <sstream>
#include <string_view>

#include "common/error.h"
#include "mesh/read_ply.h"
#include "mesh/read_stl.h"

namespace vp {

namespace {

void check_face_limit(std::uint64_t faces, std::size_t max_triangles) {
  if (faces > max_triangles) {
    throw Error(ErrorCode::too_large, "header declares " + std::to_string(faces) +
                                          " faces, over the limit of " +
                                          std::to_string(max_triangles));
  }
}

void check_fits(std::uint64_t count, std::uint64_t min_bytes_each, std::size_t available,
                const char* what) {
  if (count > 0 && count > available / min_bytes_each) {
    throw Error(ErrorCode::bad_input, std::string("header declares ") + std::to_string(count) +
                                          " " + what + " but the file has only " +
                                          std::to_string(available) + " bytes (truncated?)");
  }
}

std::string_view as_text(std::span<const std::byte> bytes, std::size_t max) {
  return {reinterpret_cast<const char*>(bytes.data()), std::min(bytes.size(), max)};
}

void check_ply(std::span<const std::byte> bytes, std::size_t max_triangles) {
  const auto extents = ply_element_extents(bytes);
  for (const PlyElementExtent& e : extents) {
    if (e.name == "face" || e.name == "tristrips") check_face_limit(e.count, max_triangles);
  }
  // Each element's items must fit in what the elements before it left of the file. (The header's
  // own bytes count too: a loose bound that also covers the last ASCII value's missing separator.)
  std::uint64_t left = bytes.size();
  for (const PlyElementExtent& e : extents) {
    if (e.min_bytes == 0) continue;  // no properties: its items take no bytes
    const std::string what = e.name == "vertex" ? "vertices"
                             : e.name == "face" ? "faces"
                                                : "'" + e.name + "' items";
    check_fits(e.count, e.min_bytes, left, what.c_str());
    left -= e.count * e.min_bytes;
  }
}

void check_off(std::span<const std::byte> bytes, std::size_t max_triangles) {
  std::istringstream in{std::string(as_text(bytes, 4096))};
  std::string magic;
  in >> magic;
  if (in >> std::ws && in.peek() == 'B') {
    std::string word;
    in >> word;
    if (word == "BINARY") throw Error(ErrorCode::unsupported_format, "binary OFF is not supported");
  }
  // Skip comment lines between the magic and the counts.
  long long v = -1, f = -1;
  while (in >> std::ws && in.peek() == '#') {
    std::string comment;
    std::getline(in, comment);
  }
  in >> v >> f;
  if (!in || v < 0 || f < 0)
    throw Error(ErrorCode::bad_input, "OFF header has no vertex/face counts");
  check_face_limit(static_cast<std::uint64_t>(f), max_triangles);
  check_fits(static_cast<std::uint64_t>(v), 6, bytes.size(), "vertices");
  check_fits(static_cast<std::uint64_t>(f), 8, bytes.size(), "faces");
}

void check_stl(std::span<const std::byte> bytes, std::size_t max_triangles) {
  if (stl_is_ascii(bytes)) return;
  if (bytes.size() < 84)
    throw Error(ErrorCode::bad_input, "binary STL shorter than its 84-byte header");
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  check_face_limit(count, max_triangles);
  if (84 + 50ull * count != bytes.size()) {
    throw Error(ErrorCode::bad_input, "binary STL declares " + std::to_string(count) +
                                          " triangles (" + std::to_string(84 + 50ull * count) +
                                          " bytes) but has " + std::to_string(bytes.size()) +
                                          " bytes");
  }
}

// The JSON reader of glTF recurses once per nesting level: a file of a million '[' would overflow
// the stack. Real glTF documents nest about ten levels deep.
void check_json_depth(std::string_view json) {
  constexpr int kMaxDepth = 256;
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxDepth) {
        throw Error(ErrorCode::bad_input,
                    "glTF JSON nests deeper than " + std::to_string(kMaxDepth) + " levels");
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

void check_glb(std::span<const std::byte> bytes) {
  if (bytes.size() < 12) throw Error(ErrorCode::bad_input, "GLB shorter than its 12-byte header");
  std::uint32_t length = 0;
  std::memcpy(&length, bytes.data() + 8, 4);
  if (length > bytes.size()) {
    throw Error(ErrorCode::bad_input, "GLB declares " + std::to_string(length) + " bytes but has " +
                                          std::to_string(bytes.size()));
  }
  // Each chunk's length must fit inside the declared length: a reader allocates what it says.
  std::uint64_t offset = 12;
  std::size_t chunks = 0;
  while (offset + 8 <= length) {
    std::uint32_t chunk_length = 0, chunk_type = 0;
    std::memcpy(&chunk_length, bytes.data() + offset, 4);
    std::memcpy(&chunk_type, bytes.data() + offset + 4, 4);
    if (chunks == 0 && (chunk_type != 0x4E4F534Au || chunk_length == 0)) {
      throw Error(ErrorCode::bad_input, "GLB does not start with a JSON chunk");
    }
    if (offset + 8 + chunk_length > length) {
      throw Error(ErrorCode::bad_input, "GLB chunk " + std::to_string(chunks) + " declares " +
                                            std::to_string(chunk_length) + " bytes past the end");
    }
    if (chunks == 0) check_json_depth(as_text(bytes.subspan(offset + 8), chunk_length));
    offset += 8 + chunk_length;
    ++chunks;
  }
  if (chunks == 0) throw Error(ErrorCode::bad_input, "GLB has no chunks");
}

}  // namespace

void check_declared_counts(std::span<const std::byte> bytes, const std::string& format,
                           std::size_t max_triangles) {
  if (format == "ply") check_ply(bytes, max_triangles);
  if (format == "off") check_off(bytes, max_triangles);
  if (format == "stl") check_stl(bytes, max_triangles);
  if (format == "glb") check_glb(bytes);
  if (format == "gltf") check_json_depth(as_text(bytes, bytes.size()));
}

}  // namespace vp
