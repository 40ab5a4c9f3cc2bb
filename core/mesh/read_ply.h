#pragma once
// Our own PLY reader (ascii, binary little- and big-endian), with face lists and triangle strips
// (element "tristrips", -1 restarts a strip), which assimp does not read. Every count and index is
// checked against the bytes actually present.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace vp {

struct PlyElementExtent {
  std::string name;             ///< "vertex", "face", ...
  std::uint64_t count = 0;      ///< items the header declares
  std::uint64_t min_bytes = 0;  ///< fewest body bytes one item can take (lists empty)
};

/// The elements the header declares, each with the fewest bytes an item takes in the body: the
/// sizes of its property types in binary, two characters a value (digit, separator) in ASCII.
/// Throws bad_input for a malformed header.
std::vector<PlyElementExtent> ply_element_extents(std::span<const std::byte> bytes);

/// Parses a PLY file; polygons are fan-triangulated. Throws bad_input with the reason.
Mesh read_ply(std::span<const std::byte> bytes);

}  // namespace vp
