#pragma once
// The one error mechanism of Viewpoint: a function that cannot do its job throws vp::Error with a
// code that boundaries map to an exit status (CLI) or an HTTP status (server). Broken invariants
// use VP_CHECK.
#include <stdexcept>
#include <string>

namespace vp {

enum class ErrorCode {
  invalid_argument,  ///< a caller passed a setting outside its range (HTTP 400, CLI 2)
  bad_input,         ///< input data is malformed, truncated, NaN, degenerate (HTTP 400/422, CLI 1)
  unsupported_format,  ///< the file format is not one we read (HTTP 415, CLI 1)
  too_large,           ///< over a configured limit (HTTP 413, CLI 1)
  not_found,           ///< (HTTP 404)
  conflict,            ///< (HTTP 409)
  unavailable,         ///< temporarily unable, e.g. a queue is full (HTTP 503)
  internal,            ///< a bug: an invariant did not hold (HTTP 500)
  bad_request,         ///< a malformed request: HTTP framing, target, headers (HTTP 400)
  unauthorized,        ///< a missing or wrong credential (HTTP 401)
  method_not_allowed,  ///< the path exists, not with this method (HTTP 405)
  headers_too_large,   ///< request header fields over the limit (HTTP 431)
};

const char* to_string(ErrorCode code) noexcept;

class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ErrorCode code() const noexcept { return code_; }

 private:
  ErrorCode code_;
};

[[noreturn]] void throw_check_failure(const char* expression, const char* file, int line);

}  // namespace vp

/// Checks an invariant that only a bug can break; throws vp::Error(internal) when it fails.
#define VP_CHECK(condition)                                      \
  do {                                                           \
    if (!(condition)) {                                          \
      ::vp::throw_check_failure(#condition, __FILE__, __LINE__); \
    }                                                            \
  } while (false)
