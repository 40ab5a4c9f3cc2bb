#pragma once
// Splitting a request target into decoded path segments and query parameters. Percent-decoding is
// strict: a bad escape or an encoded NUL is a 400, not a guess.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace vp::server {

struct Target {
  std::string path;                          ///< still encoded, without the query
  std::vector<std::string> segments;         ///< decoded, empty segments dropped
  std::map<std::string, std::string> query;  ///< decoded; a repeated key keeps the last value
  bool has_empty_segment = false;            ///< "//" or a trailing "/" somewhere past the root
};

/// Throws vp::Error(bad_request) on a malformed target.
Target parse_target(const std::string& target);

/// Decodes %XX (and '+' as space when `plus_is_space`); nullopt on a bad escape or a NUL byte.
std::optional<std::string> percent_decode(const std::string& text, bool plus_is_space);

/// Encodes every byte but RFC 3986's unreserved ones (A-Z a-z 0-9 - . _ ~) as %XX: a value for a
/// query parameter of a link the server writes.
std::string percent_encode(const std::string& text);

/// Integer query parameter in [min, max], `fallback` when absent; vp::Error(invalid_argument)
/// otherwise.
long query_integer(const Target& target, const std::string& name, long fallback, long min,
                   long max);
/// Boolean query parameter ("true"/"false"/"1"/"0"), `fallback` when absent.
bool query_flag(const Target& target, const std::string& name, bool fallback);

}  // namespace vp::server
