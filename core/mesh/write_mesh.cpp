#include "mesh/write_mesh.h"

#include <cstring>
#include <fstream>
#include <ostream>

#include "common/error.h"

namespace vp {

namespace {

std::ofstream open_for_writing(const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error(ErrorCode::bad_input, "cannot write " + path.string());
  return out;
}

template <typename T>
void put(std::ostream& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));  // the machines we build for are little-endian
  out.write(bytes, sizeof(T));
}

}  // namespace

void write_obj(const Mesh& mesh, const std::filesystem::path& path) {
  auto out = open_for_writing(path);
  out.precision(9);
  for (const auto& v : mesh.vertices) out << "v " << v.x << ' ' << v.y << ' ' << v.z << '\n';
  for (const auto& t : mesh.triangles)
    out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  if (!out) throw Error(ErrorCode::bad_input, "cannot write " + path.string());
}

void write_ply(const Mesh& mesh, std::ostream& out, std::span<const Rgb8> colors,
               std::span<const double> quality) {
  if (!colors.empty() && colors.size() != mesh.vertices.size()) {
    throw Error(ErrorCode::invalid_argument, "write_ply: one colour per vertex expected");
  }
  if (!quality.empty() && quality.size() != mesh.vertices.size()) {
    throw Error(ErrorCode::invalid_argument, "write_ply: one quality per vertex expected");
  }
  out << "ply\nformat binary_little_endian 1.0\ncomment written by viewpoint\n"
      << "element vertex " << mesh.vertices.size()
      << "\nproperty float x\nproperty float y\nproperty float z\n";
  if (!colors.empty()) out << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (!quality.empty()) out << "property float quality\n";
  out << "element face " << mesh.triangles.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    put(out, static_cast<float>(mesh.vertices[v].x));
    put(out, static_cast<float>(mesh.vertices[v].y));
    put(out, static_cast<float>(mesh.vertices[v].z));
    if (!colors.empty()) out.write(reinterpret_cast<const char*>(colors[v].data()), 3);
    if (!quality.empty()) put(out, static_cast<float>(quality[v]));
  }
  for (const auto& t : mesh.triangles) {
    put(out, static_cast<std::uint8_t>(3));
    for (const auto i : t) put(out, static_cast<std::int32_t>(i));
  }
}

void write_ply(const Mesh& mesh, const std::filesystem::path& path, std::span<const Rgb8> colors,
               std::span<const double> quality) {
  auto out = open_for_writing(path);
  write_ply(mesh, out, colors, quality);
  if (!out) throw Error(ErrorCode::bad_input, "cannot write " + path.string());
}

}  // namespace vp
