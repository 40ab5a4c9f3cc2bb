#include "common/error.h"

namespace vp {

const char* to_string(ErrorCode code) noexcept {
  switch (code) {
    case ErrorCode::invalid_argument:
      return "invalid_argument";
    case ErrorCode::bad_input:
      return "bad_input";
    case ErrorCode::unsupported_format:
      return "unsupported_format";
    case ErrorCode::too_large:
      return "too_large";
    case ErrorCode::not_found:
      return "not_found";
    case ErrorCode::conflict:
      return "conflict";
    case ErrorCode::unavailable:
      return "unavailable";
    case ErrorCode::internal:
      return "internal";
    case ErrorCode::bad_request:
      return "bad_request";
    case ErrorCode::unauthorized:
      return "unauthorized";
    case ErrorCode::method_not_allowed:
      return "method_not_allowed";
    case ErrorCode::headers_too_large:
      return "headers_too_large";
  }
  return "internal";
}

void throw_check_failure(const char* expression, const char* file, int line) {
  throw Error(ErrorCode::internal, std::string("check failed: ") + expression + " at " + file +
                                       ":" + std::to_string(line));
}

}  // namespace vp
