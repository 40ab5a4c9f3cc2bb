#include "reliability/bad_corpus.h"

#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "support/test_paths.h"

namespace vp::test {

namespace {

// Undoes the manifest's \xHH escapes.
std::string unescape_name(const std::string& shown) {
  std::string out;
  for (std::size_t i = 0; i < shown.size(); ++i) {
    if (shown[i] == '\\' && i + 3 < shown.size() && shown[i + 1] == 'x') {
      out += static_cast<char>(std::stoi(shown.substr(i + 2, 2), nullptr, 16));
      i += 3;
    } else {
      out += shown[i];
    }
  }
  return out;
}

ErrorCode code_named(const std::string& name) {
  if (name == "bad_input") return ErrorCode::bad_input;
  if (name == "unsupported_format") return ErrorCode::unsupported_format;
  if (name == "too_large") return ErrorCode::too_large;
  throw std::runtime_error("MANIFEST.tsv: unknown outcome '" + name + "'");
}

}  // namespace

std::filesystem::path bad_corpus_dir() {
  return test_data_dir() / "bad";
}

std::vector<BadCorpusEntry> read_bad_corpus() {
  std::ifstream in(bad_corpus_dir() / "MANIFEST.tsv");
  if (!in) throw std::runtime_error("cannot open tests/data/bad/MANIFEST.tsv");
  std::vector<BadCorpusEntry> entries;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line.front() == '#') continue;
    std::istringstream fields(line);
    BadCorpusEntry e;
    std::string outcome;
    if (!std::getline(fields, e.shown_name, '\t') || !std::getline(fields, outcome, '\t') ||
        !std::getline(fields, e.why)) {
      throw std::runtime_error("MANIFEST.tsv: malformed line '" + line + "'");
    }
    e.file = bad_corpus_dir() / unescape_name(e.shown_name);
    e.expected = code_named(outcome);
    entries.push_back(std::move(e));
  }
  return entries;
}

std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace vp::test
