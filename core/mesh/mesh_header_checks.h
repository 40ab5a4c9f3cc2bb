#pragma once
// Cheap checks of the counts a file's header declares, before any parser allocates for them: a
// header may not promise more elements than the file's bytes can hold, nor more faces than the
// limit.
#include <cstddef>
#include <span>
#include <string>

namespace vp {

/// Throws bad_input (counts the bytes cannot hold, truncated binary STL/GLB) or too_large.
void check_declared_counts(std::span<const std::byte> bytes, const std::string& format,
                           std::size_t max_triangles);

}  // namespace vp
