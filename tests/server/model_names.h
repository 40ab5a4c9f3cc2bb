#pragma once
// Names of made-up models in the index tests.
#include <string>

namespace vp::test {

/// prefix + n (not "m" + std::to_string(n): GCC 12 misreports -Wrestrict there).
inline std::string named(const char* prefix, unsigned n) {
  std::string out = prefix;
  out += std::to_string(n);
  return out;
}

}  // namespace vp::test
