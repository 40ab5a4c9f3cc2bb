#include "mesh/canonical_obj.h"

#include <charconv>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/error.h"

namespace vp {

namespace {

// The largest index any OBJ statement may hold: assimp keeps indices in 32-bit ints.
constexpr std::int64_t kLargestIndex = 0x7fffffff;

bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\v' || c == '\f';
}
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

// Statements of the text, one at a time, continuation lines joined (into a buffer; other
// statements are views of the text), with the line each starts on.
class Statements {
 public:
  explicit Statements(std::string_view text) : text_(text) {}

  bool next(std::string_view& statement) {
    if (position_ >= text_.size()) return false;
    first_line_ = line_ + 1;
    joined_.clear();
    bool continued = false;
    while (position_ < text_.size()) {
      std::size_t end = position_;
      while (end < text_.size() && text_[end] != '\n' && text_[end] != '\r') ++end;
      std::string_view raw = text_.substr(position_, end - position_);
      // "\r\n" is one line end, and so is a lone '\r' or '\n'.
      position_ =
          end + (end + 1 < text_.size() && text_[end] == '\r' && text_[end + 1] == '\n' ? 2 : 1);
      ++line_;
      while (!raw.empty() && is_blank(raw.back())) raw.remove_suffix(1);
      if (!raw.empty() && raw.back() == '\\') {
        raw.remove_suffix(1);
        joined_.append(raw).push_back(' ');
        continued = true;
        continue;
      }
      if (!continued) {
        statement = raw;
        return true;
      }
      joined_.append(raw);
      break;
    }
    statement = joined_;
    return true;
  }
  std::size_t line() const { return first_line_; }

 private:
  std::string_view text_;
  std::size_t position_ = 0;
  std::size_t line_ = 0;
  std::size_t first_line_ = 0;
  std::string joined_;
};

[[noreturn]] void fail(std::size_t line, const std::string& what) {
  throw Error(ErrorCode::bad_input, "OBJ line " + std::to_string(line) + ": " + what);
}

// "'word' what", the word cut to 32 characters. (By appends: GCC 12 warns falsely of overlapping
// copies in "'" + std::string(word).)
std::string quoted(std::string_view word, std::string_view what) {
  std::string out = "'";
  out.append(word.substr(0, 32)).append("' ").append(what);
  return out;
}

// The blank-separated words of a statement (the comment from '#' on left out) into `out`.
void words_of(std::string_view statement, std::vector<std::string_view>& out) {
  if (const std::size_t hash = statement.find('#'); hash != std::string_view::npos) {
    statement = statement.substr(0, hash);
  }
  out.clear();
  std::size_t i = 0;
  while (i < statement.size()) {
    while (i < statement.size() && is_blank(statement[i])) ++i;
    const std::size_t start = i;
    while (i < statement.size() && !is_blank(statement[i])) ++i;
    if (i > start) out.push_back(statement.substr(start, i - start));
  }
}

// Appends an integer.
void append_integer(std::int64_t value, std::string& out) {
  char digits[24];
  const auto end = std::to_chars(digits, digits + sizeof digits, value).ptr;
  out.append(digits, end);
}

// A decimal number as assimp's fast_atof reads it: [+-] digits [. digits] [e [+-] digits], with
// digits on at least one side of the point.
bool is_number(std::string_view w) {
  std::size_t i = 0;
  if (i < w.size() && (w[i] == '+' || w[i] == '-')) ++i;
  std::size_t digits = 0;
  for (; i < w.size() && is_digit(w[i]); ++i) ++digits;
  if (i < w.size() && w[i] == '.') {
    for (++i; i < w.size() && is_digit(w[i]); ++i) ++digits;
  }
  if (digits == 0) return false;
  if (i < w.size() && (w[i] == 'e' || w[i] == 'E')) {
    ++i;
    if (i < w.size() && (w[i] == '+' || w[i] == '-')) ++i;
    const std::size_t exponent = i;
    while (i < w.size() && is_digit(w[i])) ++i;
    if (i == exponent) return false;
  }
  return i == w.size();
}

// An index of a face corner: [+-] digits, not zero, at most kLargestIndex in size.
std::optional<std::int64_t> index_of(std::string_view w) {
  std::size_t i = 0;
  const bool negative = !w.empty() && w[0] == '-';
  if (!w.empty() && (w[0] == '+' || w[0] == '-')) ++i;
  if (i == w.size()) return std::nullopt;
  std::int64_t value = 0;
  for (; i < w.size(); ++i) {
    if (!is_digit(w[i])) return std::nullopt;
    value = value * 10 + (w[i] - '0');
    if (value > kLargestIndex) return std::nullopt;
  }
  if (value == 0) return std::nullopt;
  return negative ? -value : value;
}

// Counts of what the statements so far have defined.
struct Counts {
  std::int64_t vertices = 0;
  std::int64_t furthest = 0;  // the largest positive vertex index of any face
  std::size_t furthest_line = 0;
};

// "v", "vt" or "vn" with an allowed number of numbers, written with the numbers as they are.
void write_vector(std::string_view keyword, const std::vector<std::string_view>& words,
                  std::size_t line, std::string& out) {
  const std::size_t n = words.size() - 1;
  const bool allowed = keyword == "v"    ? n == 3 || n == 4 || n == 6
                       : keyword == "vt" ? n == 2 || n == 3
                                         : n == 3;
  if (!allowed) {
    std::string why = "'";
    why += keyword;
    why += "' with ";
    why += std::to_string(n);
    why += keyword == "v"    ? " numbers (a vertex has 3, 4 or 6)"
           : keyword == "vt" ? " numbers (a texture coordinate has 2 or 3)"
                             : " numbers (a normal has 3)";
    fail(line, why);
  }
  out.append(keyword);
  for (std::size_t i = 1; i < words.size(); ++i) {
    if (!is_number(words[i])) {
      fail(line, quoted(words[i], "is not a number"));
    }
    out.append(" ").append(words[i]);
  }
  out.push_back('\n');
}

// A face, each corner's vertex resolved to its positive index.
void write_face(const std::vector<std::string_view>& words, std::size_t line, Counts& counts,
                std::string& out) {
  if (words.size() == 1) return;  // no corners: nothing to draw
  out.append("f");
  for (std::size_t i = 1; i < words.size(); ++i) {
    const std::string_view corner = words[i];
    std::string_view parts[3];
    std::size_t count = 0, start = 0;
    for (std::size_t k = 0; k <= corner.size(); ++k) {
      if (k == corner.size() || corner[k] == '/') {
        if (count == 3) fail(line, "a face corner has at most vertex/texture/normal");
        parts[count++] = corner.substr(start, k - start);
        start = k + 1;
      }
    }
    const auto vertex = index_of(parts[0]);
    if (!vertex) {
      fail(line, quoted(corner, "is not a vertex index"));
    }
    std::int64_t resolved = *vertex;
    if (resolved < 0) {
      resolved += counts.vertices + 1;  // -1 is the last vertex read
      if (resolved < 1) {
        fail(line, "relative index " + std::to_string(*vertex) + " before the first vertex (" +
                       std::to_string(counts.vertices) + " read so far)");
      }
    } else if (resolved > counts.furthest) {
      counts.furthest = resolved;
      counts.furthest_line = line;
    }
    out.push_back(' ');
    append_integer(resolved, out);
    // v/vt, v/vt/vn and v//vn; "v/" is the vertex alone.
    if (count == 2 && parts[1].empty()) continue;
    for (std::size_t p = 1; p < count; ++p) {
      out.push_back('/');
      if (p == 1 && parts[p].empty()) continue;
      const auto other = index_of(parts[p]);
      if (!other) {
        fail(line, quoted(corner, "is not a face corner"));
      }
      append_integer(*other, out);
    }
  }
  out.push_back('\n');
}

}  // namespace

std::string canonical_obj(std::string_view text) {
  if (text.find('\0') != std::string_view::npos) {
    throw Error(ErrorCode::bad_input, "OBJ: a NUL byte in the text (not an OBJ file)");
  }
  std::string out;
  out.reserve(text.size());
  Counts counts;
  Statements statements(text);
  std::string_view statement;
  std::vector<std::string_view> words;
  while (statements.next(statement)) {
    words_of(statement, words);
    if (words.empty()) continue;
    const std::string_view keyword = words[0];
    const std::size_t line = statements.line();
    if (keyword == "v" || keyword == "vt" || keyword == "vn") {
      write_vector(keyword, words, line, out);
      if (keyword == "v") ++counts.vertices;
    } else if (keyword == "f") {
      write_face(words, line, counts, out);
    } else if (keyword.front() == 'f' || keyword.front() == 'l' || keyword.front() == 'p' ||
               keyword.front() == 'v') {
      // Lines, points, and what assimp would take for a face or a vertex by its first letter.
    } else {
      const std::size_t first = statement.find_first_not_of(" \t\v\f");
      out.append(statement.substr(first)).push_back('\n');
    }
  }
  if (counts.furthest > counts.vertices) {
    fail(counts.furthest_line, "vertex index " + std::to_string(counts.furthest) +
                                   " out of range (" + std::to_string(counts.vertices) +
                                   " vertices)");
  }
  return out;
}

}  // namespace vp
