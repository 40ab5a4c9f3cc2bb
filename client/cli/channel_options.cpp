#include "channel_options.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <memory>
#include <mutex>

#include "common/error.h"

namespace vp::cli {

std::set<std::string> channel_value_options() {
  return setting_value_names({SettingGroup::load, SettingGroup::channel});
}

std::set<std::string> with_channel_options(std::set<std::string> base) {
  for (auto& o : channel_value_options()) base.insert(o);
  return base;
}

AnalysisSettings analysis_settings_from(const Arguments& args) {
  AnalysisSettings settings;
  try {
    for (const SettingSpec& spec : shared_settings()) {
      if (!args.has(spec.name)) continue;
      apply_setting(settings, spec.name, spec.value ? *args.value(spec.name) : "");
    }
    finish_settings(settings);
  } catch (const Error& e) {
    throw UsageError(e.what());
  }
  return settings;
}

ChannelSettings channel_settings_from(const Arguments& args) {
  return analysis_settings_from(args).channel;
}

std::string settings_help(const std::set<std::string>& options) {
  std::string out;
  for (const SettingSpec& spec : shared_settings()) {
    if (options.count(spec.name)) out += "  " + setting_help(spec) + "\n";
  }
  return out;
}

PreparedMesh prepare_mesh(const std::filesystem::path& path, const Arguments& args) {
  PreparedMesh prepared;
  prepared.path = path;
  prepared.loaded = load_mesh_file(path, analysis_settings_from(args).load);
  prepared.normalized = normalize_to_unit_sphere(prepared.loaded.mesh, &prepared.original_sphere);
  return prepared;
}

ProgressCallback terminal_progress(const std::string& label) {
  if (!::isatty(STDERR_FILENO)) return {};
  auto last = std::make_shared<std::atomic<int>>(-1);
  auto mutex = std::make_shared<std::mutex>();
  return [label, last, mutex](std::size_t done, std::size_t total) {
    const int percent = static_cast<int>(100 * done / std::max<std::size_t>(total, 1));
    if (percent == last->exchange(percent)) return;
    std::lock_guard lock(*mutex);
    std::fprintf(stderr, "\r%s %3d%%%s", label.c_str(), percent, done == total ? "\n" : "");
    std::fflush(stderr);
  };
}

ChannelAnalysis analyze_from_options(const PreparedMesh& mesh, const Arguments& args) {
  return analyze_channel(mesh.normalized, channel_settings_from(args),
                         terminal_progress("visibility"));
}

}  // namespace vp::cli
