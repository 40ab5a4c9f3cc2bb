#pragma once
// Building responses: JSON bodies, the one error shape {"error":{"code","message"}}, and the
// mapping from vp::ErrorCode to HTTP status. JSON appears only in the routes layer.
#include <nlohmann/json.hpp>
#include <string>

#include "common/error.h"
#include "http/message.h"

namespace vp::server {

/// A handler's way to stop with an HTTP error; the router turns it into the JSON error response.
class HttpError : public std::runtime_error {
 public:
  HttpError(int status, std::string code, const std::string& message)
      : std::runtime_error(message), status_(status), code_(std::move(code)) {}
  int status() const { return status_; }
  const std::string& code() const { return code_; }

 private:
  int status_;
  std::string code_;
};

Response json_response(int status, const nlohmann::json& body);
Response error_response(int status, const std::string& code, const std::string& message);
/// 400 bad_input, 415 unsupported_format, 413 too_large, 404, 409, 503 unavailable, 500 internal.
int http_status(ErrorCode code);
Response error_response(const Error& error);
Response binary_response(std::string content_type, std::string body);

}  // namespace vp::server
