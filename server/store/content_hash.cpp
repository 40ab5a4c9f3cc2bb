#include "store/content_hash.h"

#include <boost/uuid/detail/sha1.hpp>
#include <cstdio>

namespace vp::server {

std::string content_hash(std::span<const std::byte> bytes) {
  boost::uuids::detail::sha1 sha;
  sha.process_bytes(bytes.data(), bytes.size());
  unsigned int digest[5];
  sha.get_digest(digest);
  char text[41];
  for (int i = 0; i < 5; ++i) std::snprintf(text + 8 * i, 9, "%08x", digest[i]);
  return std::string(text, 40);
}

std::string model_id_for_hash(const std::string& hash) {
  return hash.substr(0, 16);
}

bool is_model_id(const std::string& text) {
  if (text.size() != 16) return false;
  for (char c : text) {
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  }
  return true;
}

}  // namespace vp::server
