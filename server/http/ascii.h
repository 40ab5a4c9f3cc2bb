#pragma once
// ASCII case folding for what HTTP compares case-insensitively (field names, schemes, transfer
// codings, media types) and for file extensions: never locale-dependent.
#include <string>
#include <string_view>

namespace vp::server {

inline std::string ascii_lowercase(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

}  // namespace vp::server
