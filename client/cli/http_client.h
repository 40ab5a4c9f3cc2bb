#pragma once
// A small synchronous HTTP/1.1 client (Boost.Beast) for the remote subcommands and the server's
// integration tests: one request per connection, a timeout, the API key as a Bearer token.
#include <chrono>
#include <map>
#include <string>

namespace vp::cli {

struct ServerAddress {
  std::string host = "127.0.0.1";
  std::string port = "8080";
};

/// Parses "http://HOST:PORT" (or "HOST:PORT"); throws vp::Error(invalid_argument) otherwise.
ServerAddress parse_server_url(const std::string& url);

struct HttpReply {
  int status = 0;
  std::string content_type;
  std::string body;
  std::map<std::string, std::string> headers;  ///< names lowercase
};

struct HttpCall {
  std::string method = "GET";
  std::string target = "/";
  std::string body;
  std::string content_type;
  std::string api_key;  ///< sent as "Authorization: Bearer KEY" when not empty
  std::chrono::seconds timeout{600};
};

/// A call with a method, a target and optionally a body.
HttpCall make_call(std::string method, std::string target, std::string body = "",
                   std::string content_type = "");

/// Performs the call; throws vp::Error(unavailable) when the server cannot be reached.
HttpReply http_request(const ServerAddress& server, const HttpCall& call);

/// Percent-encodes a query parameter value.
std::string url_encode(const std::string& text);

}  // namespace vp::cli
