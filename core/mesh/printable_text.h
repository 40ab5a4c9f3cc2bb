#pragma once
// Error messages quote file names and parser complaints that come from hostile input: they must
// stay one printable line of valid UTF-8 (CLI stderr, JSON error bodies, logs).
#include <cstddef>
#include <string>
#include <string_view>

namespace vp {

/// `text` with control characters and bytes that are not valid UTF-8 written as \xHH, cut to at
/// most `max_bytes` (then ending in "...").
std::string printable_text(std::string_view text, std::size_t max_bytes = 400);

}  // namespace vp
