#pragma once
// Building responses: JSON bodies, the one error shape {"error":{"code","message"}}, and the one
// mapping from vp::ErrorCode to HTTP status. JSON appears only in the routes layer.
#include <nlohmann/json.hpp>
#include <string>

#include "common/error.h"
#include "http/message.h"

namespace vp::server {

/// The text of `value`, invalid UTF-8 (e.g. from a stored name) replaced rather than thrown.
std::string json_text(const nlohmann::json& value);
Response json_response(int status, const nlohmann::json& body);
/// 400 invalid_argument, bad_input, bad_request; 401 unauthorized; 404 not_found; 405
/// method_not_allowed; 409 conflict; 413 too_large; 415 unsupported_format; 431
/// headers_too_large; 503 unavailable; 500 internal.
int http_status(ErrorCode code);
/// The JSON error answer of `error` with its status: 503 carries Retry-After, 401
/// WWW-Authenticate; an internal error keeps its details for the log, not for the client.
Response error_response(const Error& error);
Response binary_response(std::string content_type, std::string body);

}  // namespace vp::server
