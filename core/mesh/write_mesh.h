#pragma once
// Writing meshes: OBJ, and PLY (binary little-endian) with optional per-vertex colour and quality.
#include <array>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <span>

#include "common/rgb8.h"
#include "mesh/mesh.h"

namespace vp {

void write_obj(const Mesh& mesh, const std::filesystem::path& path);

/// `colors` (#V or empty) and `quality` (#V or empty) become vertex properties red/green/blue,
/// quality.
void write_ply(const Mesh& mesh, const std::filesystem::path& path,
               std::span<const Rgb8> colors = {}, std::span<const double> quality = {});

/// The same PLY into a stream (vertices and triangles in the mesh's own order and numbering).
void write_ply(const Mesh& mesh, std::ostream& out, std::span<const Rgb8> colors = {},
               std::span<const double> quality = {});

}  // namespace vp
