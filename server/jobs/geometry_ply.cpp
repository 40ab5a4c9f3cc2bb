#include "jobs/geometry_ply.h"

#include <sstream>

#include "mesh/write_mesh.h"

namespace vp::server {

std::vector<std::byte> geometry_ply(const Mesh& mesh) {
  std::ostringstream ply;
  write_ply(mesh, ply);
  const std::string bytes = std::move(ply).str();
  const auto* data = reinterpret_cast<const std::byte*>(bytes.data());
  return std::vector<std::byte>(data, data + bytes.size());
}

std::vector<std::byte> geometry_ply_of_file(std::span<const std::byte> file,
                                            const std::string& format, const LoadOptions& options) {
  return geometry_ply(load_mesh_memory(file, format, options).mesh);
}

}  // namespace vp::server
