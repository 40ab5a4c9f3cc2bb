#include "http_client.h"

#include <algorithm>
#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <cctype>

#include "common/error.h"

namespace vp::cli {

namespace beast = boost::beast;
namespace http = beast::http;
using tcp = boost::asio::ip::tcp;

ServerAddress parse_server_url(const std::string& url) {
  std::string rest = url;
  if (rest.starts_with("http://")) rest = rest.substr(7);
  if (rest.starts_with("https://")) {
    throw Error(ErrorCode::invalid_argument, "https is not supported; use http://HOST:PORT");
  }
  if (const auto slash = rest.find('/'); slash != std::string::npos) rest = rest.substr(0, slash);
  ServerAddress address;
  const auto colon = rest.rfind(':');
  if (rest.empty() || colon == 0)
    throw Error(ErrorCode::invalid_argument, "bad server URL '" + url + "'");
  if (colon == std::string::npos) {
    address.host = rest;
    address.port = "80";
  } else {
    address.host = rest.substr(0, colon);
    address.port = rest.substr(colon + 1);
    const bool digits =
        !address.port.empty() && std::all_of(address.port.begin(), address.port.end(),
                                             [](unsigned char c) { return std::isdigit(c); });
    if (!digits) throw Error(ErrorCode::invalid_argument, "bad port in server URL '" + url + "'");
  }
  return address;
}

HttpCall make_call(std::string method, std::string target, std::string body,
                   std::string content_type) {
  HttpCall call;
  call.method = std::move(method);
  call.target = std::move(target);
  call.body = std::move(body);
  call.content_type = std::move(content_type);
  return call;
}

HttpReply http_request(const ServerAddress& server, const HttpCall& call) {
  boost::asio::io_context io;
  beast::tcp_stream stream(io);
  beast::error_code ec;
  tcp::resolver resolver(io);
  const auto endpoints = resolver.resolve(server.host, server.port, ec);
  if (ec)
    throw Error(ErrorCode::unavailable, "cannot resolve " + server.host + ": " + ec.message());
  stream.expires_after(call.timeout);
  stream.connect(endpoints, ec);
  if (ec) {
    throw Error(ErrorCode::unavailable,
                "cannot connect to " + server.host + ":" + server.port + ": " + ec.message());
  }
  http::request<http::string_body> request{http::string_to_verb(call.method), call.target, 11};
  if (request.method() == http::verb::unknown) request.method_string(call.method);
  request.set(http::field::host, server.host);
  request.set(http::field::user_agent, "viewpoint");
  if (!call.api_key.empty()) request.set(http::field::authorization, "Bearer " + call.api_key);
  if (!call.content_type.empty()) request.set(http::field::content_type, call.content_type);
  request.body() = call.body;
  request.prepare_payload();
  http::write(stream, request, ec);
  // A server may answer (413) and close before it has read the whole body: still read the answer.
  beast::flat_buffer buffer;
  http::response_parser<http::string_body> parser;
  parser.body_limit(1ull << 32);
  http::read(stream, buffer, parser, ec);
  if (ec) {
    throw Error(ErrorCode::unavailable,
                "no answer from " + server.host + ":" + server.port + ": " + ec.message());
  }
  const auto& response = parser.get();
  HttpReply reply;
  reply.status = static_cast<int>(response.result_int());
  reply.content_type = std::string(response[http::field::content_type]);
  reply.body = response.body();
  for (const auto& field : response) {
    std::string name(field.name_string());
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    reply.headers[name] = std::string(field.value());
  }
  stream.socket().shutdown(tcp::socket::shutdown_both, ec);
  return reply;
}

std::string url_encode(const std::string& text) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : text) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~') {
      out.push_back(static_cast<char>(c));
    } else {
      out.push_back('%');
      out.push_back(hex[c >> 4]);
      out.push_back(hex[c & 15]);
    }
  }
  return out;
}

}  // namespace vp::cli
