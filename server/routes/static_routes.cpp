// The web client: files under the web root, "/" as index.html, and "/vendor/three/..." mapped to
// node_modules/three (nothing else of node_modules). A path can never leave its root: "." and ".."
// segments (also percent-encoded ones, decoded before this check), backslashes and hidden files are
// refused, and the resolved file (after symlinks) must still lie under the resolved root.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "routes/handlers.h"
#include "routes/responses.h"

namespace vp::server {
namespace {

namespace fs = std::filesystem;

std::string content_type_for(const fs::path& path) {
  static const std::pair<const char*, const char*> types[] = {
      {".html", "text/html; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},
      {".mjs", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".json", "application/json"},
      {".svg", "image/svg+xml"},
      {".png", "image/png"},
      {".jpg", "image/jpeg"},
      {".ico", "image/x-icon"},
      {".wasm", "application/wasm"},
      {".map", "application/json"},
      {".txt", "text/plain; charset=utf-8"},
      {".glb", "model/gltf-binary"},
      {".gltf", "model/gltf+json"},
  };
  const std::string extension = path.extension().string();
  for (const auto& [ext, type] : types) {
    if (extension == ext) return type;
  }
  return "application/octet-stream";
}

bool is_under(const fs::path& path, const fs::path& root) {
  auto p = path.begin();
  for (auto r = root.begin(); r != root.end(); ++r, ++p) {
    if (p == path.end() || *p != *r) return false;
  }
  return true;
}

Response not_found() {
  return error_response(Error(ErrorCode::not_found, "no such file"));
}

}  // namespace

Response static_file(const Request& request, const Target& target, const std::string& web_root) {
  (void)request;
  std::vector<std::string> segments = target.segments;
  fs::path root = web_root;
  if (segments.empty()) segments = {"index.html"};
  if (segments.size() >= 2 && segments[0] == "vendor" && segments[1] == "three") {
    root /= fs::path("node_modules") / "three";
    segments.erase(segments.begin(), segments.begin() + 2);
  } else if (segments[0] == "node_modules") {
    return not_found();
  }
  fs::path relative;
  for (const std::string& segment : segments) {
    if (segment == "." || segment == ".." || segment.starts_with('.') ||
        segment.find('/') != std::string::npos || segment.find('\\') != std::string::npos) {
      return not_found();
    }
    relative /= segment;
  }
  std::error_code ec;
  const fs::path canonical_root = fs::canonical(root, ec);
  if (ec) return not_found();
  const fs::path file = fs::canonical(canonical_root / relative, ec);
  if (ec || !is_under(file, canonical_root) || !fs::is_regular_file(file, ec)) return not_found();
  std::ifstream in(file, std::ios::binary);
  if (!in) return not_found();
  std::ostringstream content;
  content << in.rdbuf();
  Response response = binary_response(content_type_for(file), content.str());
  response.headers.emplace_back("Cache-Control", "no-cache");
  response.headers.emplace_back("X-Content-Type-Options", "nosniff");
  return response;
}

}  // namespace vp::server
