#pragma once
// Where test data lives. Tests that need ../shared/data call shared_data_or_skip(), which skips the
// test with a message on a fresh clone.
#include <filesystem>
#include <optional>
#include <string>

namespace vp::test {

/// tests/data of the source tree (procedural and hostile meshes the project ships).
std::filesystem::path test_data_dir();
/// build/data: files generated at build time (npm bunny.obj, teapot.obj).
std::filesystem::path generated_data_dir();
/// The build directory (for build/bin tools and artifacts).
std::filesystem::path binary_dir();
/// ../shared/data/<relative> if present.
std::optional<std::filesystem::path> shared_data(const std::string& relative);
/// A fresh empty temporary directory, removed at process exit.
std::filesystem::path temporary_directory(const std::string& tag);

}  // namespace vp::test

/// Inside a TEST: the shared data file, or GTEST_SKIP with a message when ../shared is absent.
#define VP_SHARED_DATA_OR_SKIP(var, relative)                                        \
  const auto var##_optional = ::vp::test::shared_data(relative);                     \
  if (!var##_optional) GTEST_SKIP() << "../shared/data/" << (relative) << " absent"; \
  const std::filesystem::path var = *var##_optional

/// Inside a TEST: a generated file (npm meshes), or skip when the npm packages are not installed.
#define VP_GENERATED_OR_SKIP(var, name)                                        \
  const std::filesystem::path var = ::vp::test::generated_data_dir() / (name); \
  if (!std::filesystem::exists(var))                                           \
  GTEST_SKIP() << (name) << " not generated (npm packages absent)"
