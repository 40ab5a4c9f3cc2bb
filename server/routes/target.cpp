#include "routes/target.h"

#include <charconv>

#include "common/error.h"

namespace vp::server {
namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string decode_or_throw(const std::string& text, bool plus_is_space) {
  auto decoded = percent_decode(text, plus_is_space);
  if (!decoded) throw Error(ErrorCode::bad_request, "bad percent-encoding in the request target");
  return *decoded;
}

}  // namespace

std::optional<std::string> percent_decode(const std::string& text, bool plus_is_space) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '%') {
      if (i + 2 >= text.size()) return std::nullopt;
      const int high = hex_value(text[i + 1]);
      const int low = hex_value(text[i + 2]);
      if (high < 0 || low < 0) return std::nullopt;
      const char byte = static_cast<char>(high * 16 + low);
      if (byte == '\0') return std::nullopt;
      out.push_back(byte);
      i += 2;
    } else if (c == '+' && plus_is_space) {
      out.push_back(' ');
    } else if (c == '\0') {
      return std::nullopt;
    } else {
      out.push_back(c);
    }
  }
  return out;
}

std::string percent_encode(const std::string& text) {
  static constexpr char digits[] = "0123456789ABCDEF";
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    const bool unreserved = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') ||
                            (c >= '0' && c <= '9') || c == '-' || c == '.' || c == '_' || c == '~';
    if (unreserved) {
      out.push_back(c);
    } else {
      out.push_back('%');
      out.push_back(digits[byte >> 4]);
      out.push_back(digits[byte & 15]);
    }
  }
  return out;
}

Target parse_target(const std::string& raw) {
  if (raw.empty() || raw[0] != '/') throw Error(ErrorCode::bad_request, "target must start with /");
  Target target;
  const auto question = raw.find('?');
  target.path = raw.substr(0, question);
  std::size_t start = 1;
  while (start <= target.path.size()) {
    const auto slash = target.path.find('/', start);
    const auto end = slash == std::string::npos ? target.path.size() : slash;
    const std::string segment = target.path.substr(start, end - start);
    if (segment.empty()) {
      if (end < target.path.size() || target.path.size() > 1) target.has_empty_segment = true;
    } else {
      target.segments.push_back(decode_or_throw(segment, false));
    }
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  if (question != std::string::npos) {
    const std::string query = raw.substr(question + 1);
    std::size_t begin = 0;
    while (begin <= query.size()) {
      const auto amp = query.find('&', begin);
      const auto end = amp == std::string::npos ? query.size() : amp;
      const std::string pair = query.substr(begin, end - begin);
      if (!pair.empty()) {
        const auto eq = pair.find('=');
        const std::string key = decode_or_throw(pair.substr(0, eq), true);
        const std::string value =
            eq == std::string::npos ? std::string() : decode_or_throw(pair.substr(eq + 1), true);
        target.query[key] = value;
      }
      if (amp == std::string::npos) break;
      begin = amp + 1;
    }
  }
  return target;
}

long query_integer(const Target& target, const std::string& name, long fallback, long min,
                   long max) {
  const auto it = target.query.find(name);
  if (it == target.query.end()) return fallback;
  long value = 0;
  const std::string& text = it->second;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || value < min || value > max) {
    throw Error(
        ErrorCode::invalid_argument,
        name + " must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  return value;
}

bool query_flag(const Target& target, const std::string& name, bool fallback) {
  const auto it = target.query.find(name);
  if (it == target.query.end()) return fallback;
  if (it->second == "true" || it->second == "1" || it->second.empty()) return true;
  if (it->second == "false" || it->second == "0") return false;
  throw Error(ErrorCode::invalid_argument, name + " must be true or false");
}

}  // namespace vp::server
