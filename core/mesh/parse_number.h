#pragma once
// One number token of a text mesh format, parsed whole.
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>

namespace vp {

/// The token as a double if all of it is one number (strtod syntax: NaN and infinity parse, so
/// validation can refuse them with the vertex named); nullopt if empty or followed by anything.
inline std::optional<double> parse_number(std::string_view token) {
  const std::string text(token);  // strtod needs a terminated string
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) return std::nullopt;
  return value;
}

}  // namespace vp
