#include "yaml_subset.h"

#include <stdexcept>
#include <vector>

namespace vp::server::test {
namespace {

struct Line {
  int indent;
  std::string text;
  int number;
};

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(' ');
  if (begin == std::string::npos) return "";
  return s.substr(begin, s.find_last_not_of(' ') - begin + 1);
}

[[noreturn]] void fail(const Line& line, const std::string& why) {
  throw std::runtime_error("yaml line " + std::to_string(line.number) + ": " + why);
}

nlohmann::json scalar(const std::string& raw) {
  const std::string text = trim(raw);
  if (text.size() >= 2 && (text.front() == '"' || text.front() == '\'')) {
    if (text.back() != text.front()) throw std::runtime_error("unterminated quote: " + text);
    return text.substr(1, text.size() - 2);
  }
  if (text.starts_with('[')) {
    if (!text.ends_with(']')) throw std::runtime_error("unterminated flow sequence: " + text);
    nlohmann::json items = nlohmann::json::array();
    const std::string inner = trim(text.substr(1, text.size() - 2));
    std::size_t begin = 0;
    while (!inner.empty() && begin <= inner.size()) {
      const auto comma = inner.find(',', begin);
      items.push_back(scalar(
          inner.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin)));
      if (comma == std::string::npos) break;
      begin = comma + 1;
    }
    return items;
  }
  if (text == "{}") return nlohmann::json::object();
  if (text == "true") return true;
  if (text == "false") return false;
  if (text == "null" || text == "~") return nullptr;
  return text;
}

class Parser {
 public:
  explicit Parser(std::vector<Line> lines) : lines_(std::move(lines)) {}

  nlohmann::json document() {
    if (lines_.empty()) return nullptr;
    auto result = node(lines_[0].indent);
    if (at_ < lines_.size()) fail(lines_[at_], "unexpected indentation");
    return result;
  }

 private:
  nlohmann::json node(int indent) {
    const Line& line = lines_[at_];
    if (line.text == "-" || line.text.starts_with("- ")) return sequence(indent);
    return mapping(indent);
  }

  nlohmann::json sequence(int indent) {
    nlohmann::json items = nlohmann::json::array();
    while (at_ < lines_.size() && lines_[at_].indent == indent &&
           (lines_[at_].text == "-" || lines_[at_].text.starts_with("- "))) {
      Line& line = lines_[at_];
      const std::string rest = line.text == "-" ? "" : trim(line.text.substr(2));
      if (rest.empty()) {
        ++at_;
        if (at_ >= lines_.size() || lines_[at_].indent <= indent) fail(line, "empty item");
        items.push_back(node(lines_[at_].indent));
      } else if (is_key_line(rest)) {
        // "- key: value" opens a mapping whose keys sit two columns further in.
        line.text = rest;
        line.indent = indent + 2;
        items.push_back(mapping(indent + 2));
      } else {
        items.push_back(scalar(rest));
        ++at_;
      }
    }
    return items;
  }

  static bool is_key_line(const std::string& text) {
    if (text.starts_with('"') || text.starts_with('\'')) {
      const auto close = text.find(text[0], 1);
      return close != std::string::npos && text.substr(close + 1).starts_with(':');
    }
    const auto colon = text.find(':');
    return colon != std::string::npos && (colon + 1 == text.size() || text[colon + 1] == ' ');
  }

  nlohmann::json mapping(int indent) {
    nlohmann::json object = nlohmann::json::object();
    while (at_ < lines_.size() && lines_[at_].indent == indent) {
      const Line line = lines_[at_];
      if (!is_key_line(line.text)) fail(line, "expected 'key: value'");
      std::size_t colon;
      std::string key;
      if (line.text[0] == '"' || line.text[0] == '\'') {
        const auto close = line.text.find(line.text[0], 1);
        key = line.text.substr(1, close - 1);
        colon = close + 1;
      } else {
        colon = line.text.find(':');
        key = line.text.substr(0, colon);
      }
      if (object.contains(key)) fail(line, "duplicate key '" + key + "'");
      const std::string rest = trim(line.text.substr(colon + 1));
      ++at_;
      if (rest == ">-" || rest == ">" || rest == "|") {
        std::string folded;
        while (at_ < lines_.size() && lines_[at_].indent > indent) {
          folded += (folded.empty() ? "" : " ") + lines_[at_].text;
          ++at_;
        }
        object[key] = folded;
      } else if (!rest.empty()) {
        object[key] = scalar(rest);
      } else if (at_ < lines_.size() &&
                 (lines_[at_].indent > indent ||
                  (lines_[at_].indent == indent && lines_[at_].text.starts_with("- ")))) {
        object[key] = node(lines_[at_].indent);
      } else {
        object[key] = nullptr;
      }
    }
    if (at_ < lines_.size() && lines_[at_].indent > indent) fail(lines_[at_], "bad indentation");
    return object;
  }

  std::vector<Line> lines_;
  std::size_t at_ = 0;
};

}  // namespace

nlohmann::json parse_yaml_subset(const std::string& text) {
  std::vector<Line> lines;
  std::size_t begin = 0;
  int number = 0;
  while (begin < text.size()) {
    auto end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string raw = text.substr(begin, end - begin);
    ++number;
    begin = end + 1;
    if (raw.find('\t') != std::string::npos) throw std::runtime_error("tab in yaml");
    const std::string stripped = trim(raw);
    if (stripped.empty() || stripped.starts_with('#')) continue;
    lines.push_back({static_cast<int>(raw.find_first_not_of(' ')), stripped, number});
  }
  return Parser(std::move(lines)).document();
}

}  // namespace vp::server::test
