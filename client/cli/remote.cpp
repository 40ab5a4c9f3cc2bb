#include "remote.h"

#include <cstdlib>

#include "common/error.h"

namespace vp::cli {

Remote remote_from(const Arguments& args) {
  const char* env_server = std::getenv("VIEWPOINT_SERVER");
  const char* env_key = std::getenv("VIEWPOINT_API_KEY");
  Remote remote;
  remote.server = parse_server_url(
      args.value_or("server", env_server && *env_server ? env_server : "http://127.0.0.1:8080"));
  remote.api_key = env_key ? env_key : "";
  return remote;
}

nlohmann::json reply_json(const HttpReply& reply) {
  auto json = nlohmann::json::parse(reply.body, nullptr, false);
  if (json.is_discarded()) throw Error(ErrorCode::bad_input, "server answered with invalid JSON");
  return json;
}

HttpReply remote_call(const Remote& remote, HttpCall call) {
  call.api_key = remote.api_key;
  HttpReply reply = http_request(remote.server, call);
  if (reply.status >= 200 && reply.status < 300) return reply;
  std::string message = "HTTP " + std::to_string(reply.status);
  const auto json = nlohmann::json::parse(reply.body, nullptr, false);
  if (!json.is_discarded() && json.contains("error") && json["error"].contains("message")) {
    message += ": " + json["error"]["message"].get<std::string>();
  }
  const ErrorCode code = reply.status == 404   ? ErrorCode::not_found
                         : reply.status == 413 ? ErrorCode::too_large
                         : reply.status == 415 ? ErrorCode::unsupported_format
                         : reply.status >= 500 ? ErrorCode::unavailable
                                               : ErrorCode::bad_input;
  throw Error(code, message);
}

}  // namespace vp::cli
