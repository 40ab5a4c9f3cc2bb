#include "mesh/read_off.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/error.h"

namespace vp {

namespace {

// Splits the text into lines without comments, skipping blank ones; keeps line numbers for errors.
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}

  bool next(std::string_view& line) {
    while (position_ < text_.size()) {
      const std::size_t end = std::min(text_.find('\n', position_), text_.size());
      std::string_view raw = text_.substr(position_, end - position_);
      position_ = end + 1;
      ++number_;
      if (const auto hash = raw.find('#'); hash != std::string_view::npos)
        raw = raw.substr(0, hash);
      const auto first = raw.find_first_not_of(" \t\r");
      if (first == std::string_view::npos) continue;
      line = raw.substr(first);
      return true;
    }
    return false;
  }
  std::size_t number() const { return number_; }

 private:
  std::string_view text_;
  std::size_t position_ = 0;
  std::size_t number_ = 0;
};

[[noreturn]] void fail(const Lines& lines, const std::string& what) {
  throw Error(ErrorCode::bad_input, "OFF line " + std::to_string(lines.number()) + ": " + what);
}

// Reads whitespace-separated numbers of one line.
std::vector<double> numbers_of(std::string_view line, const Lines& lines) {
  std::vector<double> out;
  std::string buffer(line);
  const char* p = buffer.c_str();
  while (*p) {
    while (*p == ' ' || *p == '\t' || *p == '\r') ++p;
    if (!*p) break;
    char* end = nullptr;
    errno = 0;
    const double x = std::strtod(p, &end);
    if (end == p) fail(lines, "expected a number");
    out.push_back(x);
    p = end;
  }
  return out;
}

// A count or index: whole, non-negative, and small enough to convert without overflow.
bool is_whole(double x) {
  return x >= 0 && x < 0x1p53 && x == std::floor(x);
}

}  // namespace

Mesh read_off(std::string_view text) {
  Lines lines(text);
  std::string_view line;
  if (!lines.next(line)) throw Error(ErrorCode::bad_input, "empty OFF file");
  // The header keyword may share its line with the counts ("OFF 8 12 0").
  std::size_t keyword_end = 0;
  while (keyword_end < line.size() && std::isalpha(static_cast<unsigned char>(line[keyword_end])))
    ++keyword_end;
  const std::string_view keyword = line.substr(0, keyword_end);
  if (keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF")
    fail(lines, "missing OFF header");
  if (keyword.find('4') != std::string_view::npos || keyword.find("n") != std::string_view::npos) {
    fail(lines, "only 3-dimensional OFF is supported");
  }
  std::string_view rest = line.substr(keyword_end);
  if (rest.find("BINARY") != std::string_view::npos) {
    throw Error(ErrorCode::unsupported_format, "binary OFF is not supported");
  }
  std::vector<double> counts = numbers_of(rest, lines);
  if (counts.empty()) {
    if (!lines.next(line)) fail(lines, "missing vertex and face counts");
    counts = numbers_of(line, lines);
  }
  if (counts.size() < 2 || !is_whole(counts[0]) || !is_whole(counts[1])) {
    fail(lines, "expected vertex and face counts");
  }
  const auto vertex_count = static_cast<std::size_t>(counts[0]);
  const auto face_count = static_cast<std::size_t>(counts[1]);

  // Reserve only what the text can hold (a vertex line takes at least 6 bytes, a face line 8):
  // the counts are the file's word, not a promise.
  Mesh mesh;
  mesh.vertices.reserve(std::min(vertex_count, text.size() / 6));
  for (std::size_t v = 0; v < vertex_count; ++v) {
    if (!lines.next(line))
      fail(lines, "file ends after " + std::to_string(v) + " of " + std::to_string(vertex_count) +
                      " vertices");
    const auto xyz = numbers_of(line, lines);
    if (xyz.size() < 3) fail(lines, "a vertex needs three coordinates");
    mesh.vertices.push_back({xyz[0], xyz[1], xyz[2]});  // extra columns (normals, colours) ignored
  }
  mesh.triangles.reserve(std::min(face_count, text.size() / 8));
  for (std::size_t f = 0; f < face_count; ++f) {
    if (!lines.next(line))
      fail(lines,
           "file ends after " + std::to_string(f) + " of " + std::to_string(face_count) + " faces");
    const auto values = numbers_of(line, lines);
    if (values.empty() || !is_whole(values[0])) fail(lines, "a face starts with its vertex count");
    const auto n = static_cast<std::size_t>(values[0]);
    if (n < 3 || values.size() < n + 1) fail(lines, "a face needs at least three vertex indices");
    std::vector<std::uint32_t> polygon;
    for (std::size_t k = 1; k <= n; ++k) {
      if (!is_whole(values[k]) || values[k] >= static_cast<double>(vertex_count)) {
        fail(lines, "vertex index " + std::to_string(values[k]) + " out of range (" +
                        std::to_string(vertex_count) + " vertices)");
      }
      polygon.push_back(static_cast<std::uint32_t>(values[k]));
    }
    for (std::size_t k = 1; k + 1 < n; ++k)
      mesh.triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
  }
  return mesh;
}

}  // namespace vp
