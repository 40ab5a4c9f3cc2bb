#pragma once
// Reading meshes from files or memory (OBJ, OFF, PLY ascii/binary, STL ascii/binary, glTF/GLB),
// triangulated and validated as hostile input. Throws vp::Error (bad_input,
// unsupported_format, too_large) with a one-line reason.
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "mesh/mesh.h"

namespace vp {

struct LoadOptions {
  std::size_t max_triangles = 5'000'000;  ///< over this: ErrorCode::too_large
};

struct LoadedMesh {
  Mesh mesh;           ///< valid: finite vertices, in-range indices, no degenerate triangle
  std::string format;  ///< "obj", "off", "ply", "stl", "gltf", "glb"
  std::size_t input_triangles = 0;        ///< triangles after triangulation, before dropping
  std::size_t degenerate_dropped = 0;     ///< zero-area or repeated-index triangles removed
  std::size_t unreferenced_vertices = 0;  ///< vertices no triangle uses (removed)
};

/// Loads a mesh file; the format is taken from the extension, or sniffed from the content.
LoadedMesh load_mesh_file(const std::filesystem::path& path, const LoadOptions& options = {});

/// Loads a mesh from bytes; `format_hint` is an extension ("obj", "ply", ...) or empty to sniff.
LoadedMesh load_mesh_memory(std::span<const std::byte> bytes, std::string_view format_hint,
                            const LoadOptions& options = {});

/// The format the bytes look like ("obj", "off", "ply", "stl", "gltf", "glb"), or empty.
std::string sniff_mesh_format(std::span<const std::byte> bytes);

/// Validates an in-memory mesh as the loader does (throws bad_input / too_large), dropping
/// degenerate triangles and unreferenced vertices.
LoadedMesh validate_mesh(Mesh mesh, const LoadOptions& options = {});

}  // namespace vp
