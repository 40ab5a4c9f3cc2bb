#pragma once
// Writers of small mesh files in every format the loader reads, for round-trip and bad-input tests.
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace vp::test {

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

inline void write_bytes(const std::filesystem::path& path, const std::vector<char>& bytes) {
  std::ofstream(path, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline std::string off_text(const Mesh& m) {
  std::ostringstream s;
  s.precision(17);
  s << "OFF\n" << m.vertices.size() << ' ' << m.triangles.size() << " 0\n";
  for (const auto& v : m.vertices) s << v.x << ' ' << v.y << ' ' << v.z << '\n';
  for (const auto& t : m.triangles) s << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  return s.str();
}

inline std::string ply_ascii_text(const Mesh& m) {
  std::ostringstream s;
  s.precision(17);
  s << "ply\nformat ascii 1.0\nelement vertex " << m.vertices.size()
    << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << m.triangles.size()
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : m.vertices) s << v.x << ' ' << v.y << ' ' << v.z << '\n';
  for (const auto& t : m.triangles) s << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  return s.str();
}

inline std::string stl_ascii_text(const Mesh& m) {
  std::ostringstream s;
  s.precision(17);
  s << "solid test\n";
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const Vec3 n = triangle_normal(m, t);
    s << "facet normal " << n.x << ' ' << n.y << ' ' << n.z << "\n outer loop\n";
    for (const auto i : m.triangles[t]) {
      s << "  vertex " << m.vertices[i].x << ' ' << m.vertices[i].y << ' ' << m.vertices[i].z
        << '\n';
    }
    s << " endloop\nendfacet\n";
  }
  s << "endsolid test\n";
  return s.str();
}

template <typename T>
void append_pod(std::vector<char>& out, T value) {
  // resize + memcpy rather than insert: GCC 12 at -O3 misreads the inlined insert as out of bounds.
  const std::size_t at = out.size();
  out.resize(at + sizeof(T));
  std::memcpy(out.data() + at, &value, sizeof(T));
}

inline std::vector<char> stl_binary_bytes(const Mesh& m) {
  std::vector<char> out(80, ' ');
  append_pod(out, static_cast<std::uint32_t>(m.triangles.size()));
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const Vec3 n = triangle_normal(m, t);
    for (const double c : {n.x, n.y, n.z}) append_pod(out, static_cast<float>(c));
    for (const auto i : m.triangles[t]) {
      for (const double c : {m.vertices[i].x, m.vertices[i].y, m.vertices[i].z}) {
        append_pod(out, static_cast<float>(c));
      }
    }
    append_pod(out, std::uint16_t{0});
  }
  return out;
}

inline std::string base64(const std::vector<char>& data) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < data.size(); i += 3) {
    std::uint32_t n = static_cast<unsigned char>(data[i]) << 16;
    if (i + 1 < data.size()) n |= static_cast<unsigned char>(data[i + 1]) << 8;
    if (i + 2 < data.size()) n |= static_cast<unsigned char>(data[i + 2]);
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += i + 1 < data.size() ? table[(n >> 6) & 63] : '=';
    out += i + 2 < data.size() ? table[n & 63] : '=';
  }
  return out;
}

/// Binary buffer of a glTF: float32 positions then uint32 indices; `json` receives the document.
inline std::vector<char> gltf_buffer_and_json(const Mesh& m, const std::string& buffer_uri,
                                              std::string& json) {
  std::vector<char> buffer;
  float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
  for (const auto& v : m.vertices) {
    const float c[3] = {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
    for (int k = 0; k < 3; ++k) {
      append_pod(buffer, c[k]);
      lo[k] = std::min(lo[k], c[k]);
      hi[k] = std::max(hi[k], c[k]);
    }
  }
  const std::size_t position_bytes = buffer.size();
  for (const auto& t : m.triangles) {
    for (const auto i : t) append_pod(buffer, static_cast<std::uint32_t>(i));
  }
  std::ostringstream s;
  s << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
    << R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
    << R"("buffers":[{"byteLength":)" << buffer.size();
  if (!buffer_uri.empty()) s << R"(,"uri":")" << buffer_uri << '"';
  s << R"(}],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":)" << position_bytes
    << R"(},{"buffer":0,"byteOffset":)" << position_bytes << R"(,"byteLength":)"
    << buffer.size() - position_bytes
    << R"(}],"accessors":[{"bufferView":0,"componentType":5126,"count":)" << m.vertices.size()
    << R"(,"type":"VEC3","min":[)" << lo[0] << ',' << lo[1] << ',' << lo[2] << "],\"max\":["
    << hi[0] << ',' << hi[1] << ',' << hi[2]
    << R"(]},{"bufferView":1,"componentType":5125,"count":)" << 3 * m.triangles.size()
    << R"(,"type":"SCALAR"}]})";
  json = s.str();
  return buffer;
}

inline std::string gltf_embedded_text(const Mesh& m) {
  std::string json;
  std::vector<char> buffer = gltf_buffer_and_json(m, "", json);
  std::string uri = "data:application/octet-stream;base64," + base64(buffer);
  gltf_buffer_and_json(m, uri, json);
  return json;
}

inline std::vector<char> glb_bytes(const Mesh& m) {
  std::string json;
  std::vector<char> buffer = gltf_buffer_and_json(m, "", json);
  while (json.size() % 4) json += ' ';
  while (buffer.size() % 4) buffer.push_back(0);
  std::vector<char> out;
  append_pod(out, std::uint32_t{0x46546C67});  // "glTF"
  append_pod(out, std::uint32_t{2});
  append_pod(out, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + buffer.size()));
  append_pod(out, static_cast<std::uint32_t>(json.size()));
  append_pod(out, std::uint32_t{0x4E4F534A});  // "JSON"
  out.insert(out.end(), json.begin(), json.end());
  append_pod(out, static_cast<std::uint32_t>(buffer.size()));
  append_pod(out, std::uint32_t{0x004E4942});  // "BIN\0"
  out.insert(out.end(), buffer.begin(), buffer.end());
  return out;
}

}  // namespace vp::test
