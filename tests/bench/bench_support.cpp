#include "bench_support.h"

#include <time.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace vp::bench {

double now_seconds() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

double process_cpu_seconds() {
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double peak_memory_mib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) {
      std::istringstream in(line.substr(6));
      double kib = 0;
      in >> kib;
      return kib / 1024.0;
    }
  }
  return 0;
}

bool reset_peak_memory() {
  std::ofstream clear("/proc/self/clear_refs");
  if (!clear) return false;
  clear << "5";
  return static_cast<bool>(clear);
}

double percentile(std::vector<double> values, double q) {
  const std::size_t i = std::min(values.size() - 1, static_cast<std::size_t>(q * values.size()));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(i), values.end());
  return values[i];
}

std::optional<std::filesystem::path> shared_data(const std::string& relative) {
  const char* env = std::getenv("VP_SHARED_DATA");
  const std::filesystem::path path = std::filesystem::path(env ? env : VP_SHARED_DATA) / relative;
  if (std::filesystem::exists(path)) return path;
  return std::nullopt;
}

std::optional<std::filesystem::path> generated_data(const std::string& name) {
  const std::filesystem::path path = std::filesystem::path(VP_GENERATED_DATA) / name;
  if (std::filesystem::exists(path)) return path;
  return std::nullopt;
}

}  // namespace vp::bench
