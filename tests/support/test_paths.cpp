#include "support/test_paths.h"

#include <unistd.h>

#include <cstdlib>
#include <mutex>
#include <vector>

namespace vp::test {

namespace {

std::vector<std::filesystem::path>& temporaries() {
  static std::vector<std::filesystem::path> dirs;
  static const bool registered = [] {
    std::atexit([] {
      std::error_code ec;
      for (const auto& d : temporaries()) std::filesystem::remove_all(d, ec);
    });
    return true;
  }();
  (void)registered;
  return dirs;
}

}  // namespace

std::filesystem::path test_data_dir() {
  return VP_TEST_DATA;
}
std::filesystem::path generated_data_dir() {
  return VP_GENERATED_DATA;
}
std::filesystem::path binary_dir() {
  return VP_BINARY_DIR;
}

std::optional<std::filesystem::path> shared_data(const std::string& relative) {
  const char* env = std::getenv("VP_SHARED_DATA");
  const std::filesystem::path root = env ? env : VP_SHARED_DATA;
  const auto path = root / relative;
  if (!std::filesystem::exists(path)) return std::nullopt;
  return path;
}

std::filesystem::path temporary_directory(const std::string& tag) {
  static std::mutex mutex;
  static int counter = 0;
  std::lock_guard lock(mutex);
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("vp-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  temporaries().push_back(dir);
  return dir;
}

}  // namespace vp::test
