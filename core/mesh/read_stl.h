#pragma once
// Our own STL reader (ASCII and binary): assimp's leaks what it allocated when an ASCII file fails
// part-way, and hostile uploads fail part-way on purpose. Corners are welded into shared vertices.
#include <cstddef>
#include <span>

#include "mesh/mesh.h"

namespace vp {

/// Whether the bytes are read as ASCII STL: they start with "solid" and are not exactly the size
/// a binary STL's triangle count implies (binary headers often start with "solid" too).
bool stl_is_ascii(std::span<const std::byte> bytes);

/// Parses an STL file; a facet loop of more than three vertices is fan-triangulated. Throws
/// bad_input with the reason (and the line, for ASCII).
Mesh read_stl(std::span<const std::byte> bytes);

}  // namespace vp
