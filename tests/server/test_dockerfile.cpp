// docker/Dockerfile builds with the same package list as CI: its build stage is Debian bookworm and
// runs .ci/install-deps (which reads .ci/packages.txt) and installs nothing else; every shared
// library its runtime stage installs belongs to a -dev package of that list.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "support/test_paths.h"

namespace {

std::filesystem::path source_dir() {
  return vp::test::test_data_dir().parent_path().parent_path();
}

std::string read(const std::filesystem::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The Dockerfile's stages: FROM line -> the instructions after it (continuations joined).
std::vector<std::pair<std::string, std::vector<std::string>>> stages(const std::string& text) {
  std::vector<std::pair<std::string, std::vector<std::string>>> result;
  std::istringstream in(text);
  std::string line, pending;
  while (std::getline(in, line)) {
    if (line.starts_with('#') || line.empty()) continue;
    pending += line;
    if (pending.ends_with('\\')) {
      pending.pop_back();
      continue;
    }
    if (pending.starts_with("FROM ")) {
      result.push_back({pending, {}});
    } else if (!result.empty()) {
      result.back().second.push_back(pending);
    }
    pending.clear();
  }
  return result;
}

std::set<std::string> ci_packages() {
  std::set<std::string> packages;
  std::istringstream in(read(source_dir() / ".ci" / "packages.txt"));
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line.starts_with('#')) continue;
    packages.insert(line.substr(0, line.find(' ')));
  }
  return packages;
}

TEST(Dockerfile, BuildStageInstallsTheCiPackageList) {
  const auto all = stages(read(source_dir() / "docker" / "Dockerfile"));
  ASSERT_GE(all.size(), 2u);
  EXPECT_TRUE(all[0].first.starts_with("FROM debian:bookworm ")) << all[0].first;
  bool copies_ci = false, runs_install = false;
  for (const std::string& instruction : all[0].second) {
    if (instruction.starts_with("COPY .ci/")) copies_ci = true;
    if (instruction.starts_with("RUN") &&
        instruction.find(".ci/install-deps") != std::string::npos) {
      runs_install = true;
    }
    EXPECT_EQ(instruction.find("apt-get install"), std::string::npos)
        << "the build stage must install only through .ci/install-deps: " << instruction;
  }
  EXPECT_TRUE(copies_ci);
  EXPECT_TRUE(runs_install);
  // CI runs the same script, and the script reads the same list.
  EXPECT_NE(read(source_dir() / ".ci" / "run").find(".ci/install-deps"), std::string::npos);
  EXPECT_NE(read(source_dir() / ".ci" / "install-deps").find("packages.txt"), std::string::npos);
}

TEST(Dockerfile, RuntimeLibrariesComeFromCiDevPackages) {
  const auto all = stages(read(source_dir() / "docker" / "Dockerfile"));
  ASSERT_GE(all.size(), 2u);
  EXPECT_TRUE(all.back().first.starts_with("FROM debian:bookworm-slim")) << all.back().first;
  // Each runtime shared library and the -dev package of the CI list it comes with.
  const std::map<std::string, std::string> runtime_of = {
      {"libembree3-3", "libembree-dev"},  {"libtbb12", "libtbb-dev"},
      {"libassimp5", "libassimp-dev"},    {"libsqlite3-0", "libsqlite3-dev"},
      {"libpng16-16", "libpng-dev"},      {"liblz4-1", "liblz4-dev"},
      {"libspdlog1.10", "libspdlog-dev"}, {"libfmt9", "libfmt-dev"},
      {"libpqxx-6.4", "libpqxx-dev"},     {"libpq5", "libpq-dev"}};
  const auto packages = ci_packages();
  std::string runtime_install;
  for (const std::string& instruction : all.back().second) {
    if (instruction.find("apt-get install") != std::string::npos) runtime_install = instruction;
  }
  ASSERT_FALSE(runtime_install.empty());
  for (const auto& [library, dev] : runtime_of) {
    EXPECT_NE(runtime_install.find(" " + library + " "), std::string::npos) << library;
    EXPECT_TRUE(packages.count(dev)) << dev << " missing from .ci/packages.txt";
  }
}

}  // namespace
