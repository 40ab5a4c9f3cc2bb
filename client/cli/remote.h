#pragma once
// What the remote subcommands share: the server address (--server or VIEWPOINT_SERVER), the API key
// (VIEWPOINT_API_KEY), and turning an error answer into a one-line failure (exit 1).
#include <nlohmann/json.hpp>
#include <string>

#include "arguments.h"
#include "http_client.h"

namespace vp::cli {

struct Remote {
  ServerAddress server;
  std::string api_key;
};

/// From --server URL (default $VIEWPOINT_SERVER, else http://127.0.0.1:8080) and
/// $VIEWPOINT_API_KEY.
Remote remote_from(const Arguments& args);

/// Performs the call; an answer outside 2xx throws vp::Error with the server's error message.
HttpReply remote_call(const Remote& remote, HttpCall call);

/// The body of a JSON answer; throws vp::Error(bad_input) when it is not JSON.
nlohmann::json reply_json(const HttpReply& reply);

}  // namespace vp::cli
