// libFuzzer target: the server's request parsing as plain functions — the request target (path
// segments, query, percent-decoding), multipart/form-data uploads, the RFC 9112 framing checks of
// a header block, and the JSON error answer built
// from whatever text an error carries. A vp::Error with a 4xx status is a correct answer; a crash,
// a sanitizer report, another exception or a broken promise is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "http/request_framing.h"
#include "routes/multipart.h"
#include "routes/responses.h"
#include "routes/target.h"

namespace {

[[noreturn]] void broken(const char* what) {
  std::fprintf(stderr, "fuzz_request_parsing: %s\n", what);
  std::abort();
}

void parse_target_of(const std::string& text) {
  try {
    const auto target = vp::server::parse_target(text);
    for (const auto& segment : target.segments) {
      if (segment.empty()) broken("empty path segment kept");
      if (segment.find('\0') != std::string::npos) broken("NUL byte in a decoded segment");
    }
  } catch (const vp::Error& e) {
    if (vp::server::http_status(e.code()) != 400) broken("a malformed target is not a 400");
  }
}

void decode(const std::string& text) {
  const auto decoded = vp::server::percent_decode(text, true);
  if (decoded && decoded->size() > text.size()) broken("decoding grew the text");
  if (decoded && decoded->find('\0') != std::string::npos) broken("decoded a NUL byte");
}

void multipart(std::string_view input) {
  const auto newline = input.find('\n');
  const std::string_view content_type = input.substr(0, newline);
  const std::string_view body =
      newline == std::string_view::npos ? std::string_view{} : input.substr(newline + 1);
  try {
    const auto boundary = vp::server::multipart_boundary(content_type);
    if (!boundary) return;
    const auto file = vp::server::extract_multipart_file(body, *boundary);
    if (body.find(file.content) == std::string_view::npos) broken("file content not in the body");
  } catch (const vp::Error& e) {
    const int status = vp::server::http_status(e.code());
    if (status < 400 || status >= 500) broken("a malformed upload is not a 4xx");
  }
}

void framing(const std::string& header_block) {
  // Any header block: a reason or none, never a crash or an exception.
  const auto problem = vp::server::framing_problem(header_block);
  if (problem && problem->empty()) broken("an empty framing reason");
}

void error_answer(const std::string& message) {
  const auto response = vp::server::error_response(vp::Error(vp::ErrorCode::bad_input, message));
  const auto parsed = nlohmann::json::parse(response.body, nullptr, false);
  if (parsed.is_discarded() || !parsed["error"]["message"].is_string()) {
    broken("error answer is not valid JSON");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 5) {
      case 0:
        parse_target_of(text);
        break;
      case 1:
        decode(text);
        break;
      case 2:
        multipart(text);
        break;
      case 3:
        framing(text);
        break;
      default:
        error_answer(text);
        break;
    }
  } catch (const std::exception& e) {
    broken(e.what());
  }
  return 0;
}
