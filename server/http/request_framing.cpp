#include "http/request_framing.h"

#include <map>
#include <vector>

#include "http/ascii.h"

namespace vp::server {
namespace {

std::string_view trim_whitespace(std::string_view text) {
  const auto begin = text.find_first_not_of(" \t");
  if (begin == std::string_view::npos) return {};
  return text.substr(begin, text.find_last_not_of(" \t") - begin + 1);
}

/// The lines of the block without their line ends, up to (not including) the empty line.
std::vector<std::string_view> header_lines(std::string_view block) {
  std::vector<std::string_view> lines;
  std::size_t at = 0;
  bool started = false;
  while (at < block.size()) {
    auto end = block.find('\n', at);
    if (end == std::string_view::npos) end = block.size();
    std::string_view line = block.substr(at, end - at);
    if (line.ends_with('\r')) line.remove_suffix(1);
    at = end + 1;
    if (line.empty()) {
      if (started) break;
      continue;  // empty lines before the request line are allowed (RFC 9112 2.2)
    }
    started = true;
    lines.push_back(line);
  }
  return lines;
}

}  // namespace

std::optional<std::string> framing_problem(std::string_view header_block) {
  const std::vector<std::string_view> lines = header_lines(header_block);
  if (lines.empty()) return std::nullopt;
  const std::string_view request_line = lines.front();
  const std::string_view version = request_line.substr(request_line.rfind(' ') + 1);
  std::map<std::string, int> count;
  std::string transfer_encoding;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::string_view line = lines[i];
    if (line.front() == ' ' || line.front() == '\t') {
      return "obsolete line folding (obs-fold) is not accepted";
    }
    const auto colon = line.find(':');
    if (colon == std::string_view::npos) continue;
    const std::string name = ascii_lowercase(line.substr(0, colon));
    ++count[name];
    if (name == "transfer-encoding") {
      transfer_encoding += std::string(line.substr(colon + 1)) + ",";
    }
  }
  if (count["host"] > 1 || (version == "HTTP/1.1" && count["host"] != 1)) {
    return "an HTTP/1.1 request needs exactly one Host header";
  }
  if (count["authorization"] > 1) return "more than one Authorization header";
  if (count["content-length"] > 1) return "more than one Content-Length header";
  if (count["transfer-encoding"] == 0) return std::nullopt;
  if (count["content-length"] > 0) return "both Transfer-Encoding and Content-Length";
  std::vector<std::string> codings;
  std::size_t at = 0;
  while (at < transfer_encoding.size()) {
    const auto comma = transfer_encoding.find(',', at);
    const auto coding = trim_whitespace(std::string_view(transfer_encoding).substr(at, comma - at));
    if (!coding.empty()) codings.push_back(ascii_lowercase(coding));
    at = comma + 1;
  }
  if (codings.size() != 1 || codings.front() != "chunked") {
    return "Transfer-Encoding must be chunked alone (no other transfer coding is supported)";
  }
  return std::nullopt;
}

}  // namespace vp::server
