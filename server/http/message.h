#pragma once
// The plain request and response every handler sees: no sockets, no Beast types, so handlers are
// tested by building a Request by hand.
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace vp::server {

struct Request {
  std::string method;                          ///< "GET", "POST", ...
  std::string target;                          ///< as sent: path and query, still percent-encoded
  std::map<std::string, std::string> headers;  ///< names lowercase
  std::string body;
  std::string request_id;

  /// A header by lowercase name.
  std::optional<std::string> header(const std::string& name) const {
    const auto it = headers.find(name);
    return it == headers.end() ? std::nullopt : std::optional(it->second);
  }
};

struct Response {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;  ///< extra headers
  std::string route = "unmatched";                           ///< route pattern, for metrics
};

/// What the routes decide from a request's headers alone, before a byte of its body is read.
struct Admission {
  std::optional<Response> refusal;  ///< answered at once (e.g. 401); the body is never read
  bool heavy = false;               ///< expensive: runs on the bounded pool of heavy requests
};

}  // namespace vp::server
