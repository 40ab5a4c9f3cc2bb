#pragma once
// Our own reader of ASCII OFF (and its COFF/NOFF/STOFF variants): assimp's silently clamps bad
// indices, which would hide a broken file.
#include <string_view>

#include "mesh/mesh.h"

namespace vp {

/// Parses ASCII OFF; polygons are fan-triangulated. Throws bad_input with the line at fault.
Mesh read_off(std::string_view text);

}  // namespace vp
