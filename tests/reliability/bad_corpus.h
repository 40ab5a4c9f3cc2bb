#pragma once
// The hostile mesh corpus of tests/data/bad: its MANIFEST.tsv read into entries, each a file and
// the typed error loading it must give.
#include <filesystem>
#include <string>
#include <vector>

#include "common/error.h"

namespace vp::test {

struct BadCorpusEntry {
  std::filesystem::path file;  ///< absolute path in tests/data/bad
  std::string shown_name;      ///< as written in the manifest (\xHH for bytes outside ASCII)
  ErrorCode expected = ErrorCode::bad_input;
  std::string why;
};

/// tests/data/bad.
std::filesystem::path bad_corpus_dir();
/// Every manifest row; throws std::runtime_error on a malformed manifest.
std::vector<BadCorpusEntry> read_bad_corpus();
/// The bytes of a file.
std::string read_bytes(const std::filesystem::path& path);
/// `text` quoted for a POSIX shell command line.
std::string shell_quote(const std::string& text);

}  // namespace vp::test
