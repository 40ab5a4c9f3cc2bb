#pragma once
#include "mesh/mesh.h"

namespace vp {

/// Splits every triangle into four at its edge midpoints (shared edges share the midpoint), so the
/// surface is unchanged and #F grows 4x.
Mesh subdivide_midpoint(const Mesh& mesh);

}  // namespace vp
