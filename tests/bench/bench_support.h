#pragma once
// Helpers shared by the benchmark programs: wall time, peak memory, data paths.
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace vp::bench {

/// Seconds since an arbitrary start (steady clock).
double now_seconds();
/// CPU seconds used by every thread of this process so far (user + system).
double process_cpu_seconds();
/// Peak resident set size of this process so far, in MiB (VmHWM).
double peak_memory_mib();
/// Resets the peak RSS counter where the kernel allows it (writes /proc/self/clear_refs); false if
/// not.
bool reset_peak_memory();
/// The value below which a share q of `values` lies: the element at floor(q n) of them sorted
/// (q = 0.5: the median, the upper one for an even count); `values` must not be empty.
double percentile(std::vector<double> values, double q);
/// ../shared/data/<relative> if present.
std::optional<std::filesystem::path> shared_data(const std::string& relative);
/// build/data/<name> (npm meshes) if present.
std::optional<std::filesystem::path> generated_data(const std::string& name);

}  // namespace vp::bench
