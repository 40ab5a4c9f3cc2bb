#include "routes/multipart.h"

#include "common/error.h"
#include "http/ascii.h"

namespace vp::server {
namespace {

/// The value of `name="..."` (or name=token) inside a header value.
std::optional<std::string> parameter(std::string_view header, std::string_view name) {
  const std::string lower = ascii_lowercase(header);
  std::size_t at = 0;
  while ((at = lower.find(name, at)) != std::string::npos) {
    const bool starts = at == 0 || lower[at - 1] == ';' || lower[at - 1] == ' ';
    const std::size_t eq = at + name.size();
    if (starts && eq < lower.size() && lower[eq] == '=') {
      std::size_t begin = eq + 1;
      if (begin < header.size() && header[begin] == '"') {
        const auto end = header.find('"', begin + 1);
        if (end == std::string_view::npos) return std::nullopt;
        return std::string(header.substr(begin + 1, end - begin - 1));
      }
      auto end = header.find(';', begin);
      if (end == std::string_view::npos) end = header.size();
      return std::string(header.substr(begin, end - begin));
    }
    at = eq;
  }
  return std::nullopt;
}

[[noreturn]] void malformed(const std::string& why) {
  throw Error(ErrorCode::bad_input, "malformed multipart body: " + why);
}

}  // namespace

std::optional<std::string> multipart_boundary(std::string_view content_type) {
  if (!ascii_lowercase(content_type).starts_with("multipart/form-data")) return std::nullopt;
  auto boundary = parameter(content_type, "boundary");
  if (!boundary || boundary->empty() || boundary->size() > 70) {
    throw Error(ErrorCode::bad_input, "multipart/form-data without a valid boundary");
  }
  return boundary;
}

UploadedFile extract_multipart_file(std::string_view body, const std::string& boundary) {
  const std::string delimiter = "--" + boundary;
  std::size_t at = body.find(delimiter);
  if (at == std::string_view::npos) malformed("no boundary");
  std::optional<UploadedFile> named_file;
  for (;;) {
    at += delimiter.size();
    if (body.substr(at, 2) == "--") break;  // closing delimiter
    if (body.substr(at, 2) != "\r\n") malformed("boundary not followed by a line break");
    at += 2;
    const auto headers_end = body.find("\r\n\r\n", at);
    if (headers_end == std::string_view::npos) malformed("part without headers");
    const std::string_view headers = body.substr(at, headers_end - at);
    const auto content_begin = headers_end + 4;
    const auto next = body.find("\r\n" + delimiter, content_begin);
    if (next == std::string_view::npos) malformed("part not terminated");
    std::optional<std::string> disposition;
    std::size_t line_begin = 0;
    while (line_begin < headers.size()) {
      auto line_end = headers.find("\r\n", line_begin);
      if (line_end == std::string_view::npos) line_end = headers.size();
      const auto line = headers.substr(line_begin, line_end - line_begin);
      if (ascii_lowercase(line).starts_with("content-disposition:")) {
        disposition = std::string(line.substr(20));
      }
      line_begin = line_end + 2;
    }
    if (disposition) {
      const auto filename = parameter(*disposition, "filename");
      const auto name = parameter(*disposition, "name");
      UploadedFile file{filename.value_or(""),
                        std::string(body.substr(content_begin, next - content_begin))};
      if (filename) return file;
      if (name == "file" && !named_file) named_file = std::move(file);
    }
    at = next + 2;
  }
  if (named_file) return *named_file;
  throw Error(ErrorCode::bad_input, "multipart body has no file part");
}

}  // namespace vp::server
