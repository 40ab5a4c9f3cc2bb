// Every file of the hostile corpus (tests/data/bad/MANIFEST.tsv) gives its typed error through the
// loader, from disk and from memory, and exit 1 with a one-line reason through the command line.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "common/error.h"
#include "mesh/load_mesh.h"
#include "reliability/bad_corpus.h"
#include "support/run_viewpoint.h"

namespace vp {
namespace {

std::span<const std::byte> as_bytes(const std::string& s) {
  return {reinterpret_cast<const std::byte*>(s.data()), s.size()};
}

std::string extension_of(const std::filesystem::path& file) {
  std::string e = file.extension().string();
  return e.empty() ? e : e.substr(1);
}

// The code of the vp::Error `load` throws; a failure (and internal) if it throws nothing.
template <typename Load>
ErrorCode error_of(Load load, const std::string& what) {
  try {
    load();
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_FALSE(message.empty()) << what;
    EXPECT_EQ(message.find('\n'), std::string::npos) << what << ": " << message;
    return e.code();
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": untyped exception: " << e.what();
    return ErrorCode::internal;
  }
  ADD_FAILURE() << what << ": accepted";
  return ErrorCode::internal;
}

TEST(BadCorpus, ManifestListsEveryFileOnce) {
  const auto entries = test::read_bad_corpus();
  ASSERT_GE(entries.size(), 100u);
  std::set<std::filesystem::path> listed;
  for (const auto& e : entries) {
    EXPECT_TRUE(listed.insert(e.file).second) << "listed twice: " << e.shown_name;
    EXPECT_TRUE(std::filesystem::is_regular_file(e.file)) << "missing: " << e.shown_name;
  }
  for (const auto& f : std::filesystem::directory_iterator(test::bad_corpus_dir())) {
    const auto name = f.path().filename();
    if (name == "MANIFEST.tsv" || name == "generate.py") continue;
    EXPECT_TRUE(listed.count(f.path())) << "not in MANIFEST.tsv: " << name;
  }
}

TEST(BadCorpus, EveryFileGivesItsErrorFromDisk) {
  for (const auto& e : test::read_bad_corpus()) {
    EXPECT_EQ(error_of([&] { load_mesh_file(e.file); }, e.shown_name), e.expected)
        << e.shown_name << " (" << e.why << ")";
  }
}

TEST(BadCorpus, EveryFileGivesItsErrorFromMemory) {
  for (const auto& e : test::read_bad_corpus()) {
    const std::string bytes = test::read_bytes(e.file);
    // With its extension as the hint, the same code as from disk.
    EXPECT_EQ(error_of([&] { load_mesh_memory(as_bytes(bytes), extension_of(e.file)); },
                       e.shown_name + " (hint)"),
              e.expected)
        << e.shown_name << " (" << e.why << ")";
    // Sniffed, the format may be misread, but it is still refused with a typed error.
    const ErrorCode sniffed =
        error_of([&] { load_mesh_memory(as_bytes(bytes), ""); }, e.shown_name + " (sniffed)");
    EXPECT_NE(sniffed, ErrorCode::internal) << e.shown_name;
    // Every other format hint too: no parser accepts another format's garbage.
    for (const char* hint : {"obj", "off", "ply", "stl", "gltf", "glb"}) {
      const ErrorCode code =
          error_of([&] { load_mesh_memory(as_bytes(bytes), hint); }, e.shown_name + " as " + hint);
      EXPECT_NE(code, ErrorCode::internal) << e.shown_name << " as " << hint;
    }
  }
}

TEST(BadCorpus, CommandLineExitsOneWithOneLine) {
  for (const auto& e : test::read_bad_corpus()) {
    const auto r = test::run_viewpoint("analyze " + test::shell_quote(e.file.string()) +
                                       " --viewpoints 12 --resolution 32x24");
    EXPECT_EQ(r.status, 1) << e.shown_name << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << e.shown_name << ": " << r.out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << e.shown_name << ": " << r.err;
    EXPECT_TRUE(!r.err.empty() && r.err.back() == '\n') << e.shown_name << ": " << r.err;
  }
}

}  // namespace
}  // namespace vp
