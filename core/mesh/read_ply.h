#pragma once
// Our own PLY reader (ascii, binary little- and big-endian), with face lists and triangle strips
// (element "tristrips", -1 restarts a strip), which assimp does not read. Every count and index is
// checked against the bytes actually present.
#include <cstddef>
#include <span>

#include "mesh/mesh.h"

namespace vp {

/// Parses a PLY file; polygons are fan-triangulated. Throws bad_input with the reason.
Mesh read_ply(std::span<const std::byte> bytes);

}  // namespace vp
