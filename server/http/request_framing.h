#pragma once
// The framing rules of RFC 9112 that keep a request from being read two ways (request smuggling),
// checked on the raw header block before Beast parses it: no obs-fold (5.2), exactly one Host in
// HTTP/1.1 (3.2), at most one Content-Length and one Authorization, and a Transfer-Encoding only as
// "chunked" alone and never beside a Content-Length (6.1, 6.3). Beast would read some of these by
// the Content-Length, or fold lines into a value, and keep the connection.
#include <optional>
#include <string>
#include <string_view>

namespace vp::server {

/// Why the header block (request line, fields, up to the empty line) cannot be trusted to frame
/// its request, or nullopt when it can. Malformed lines are left to the parser.
std::optional<std::string> framing_problem(std::string_view header_block);

}  // namespace vp::server
