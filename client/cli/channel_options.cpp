#include "channel_options.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <memory>
#include <mutex>

#include "common/error.h"

namespace vp::cli {

std::set<std::string> channel_value_options() {
  return {"viewpoints", "resolution", "input", "estimator", "samples", "max-triangles"};
}

std::set<std::string> with_channel_options(std::set<std::string> base) {
  for (auto& o : channel_value_options()) base.insert(o);
  return base;
}

namespace {

std::pair<int, int> parse_resolution(const std::string& text) {
  const auto x = text.find('x');
  int w = 0, h = 0;
  try {
    if (x == std::string::npos) throw std::invalid_argument("no x");
    std::size_t used_w = 0, used_h = 0;
    w = std::stoi(text.substr(0, x), &used_w);
    h = std::stoi(text.substr(x + 1), &used_h);
    if (used_w != x || used_h != text.size() - x - 1) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw UsageError("--resolution must look like 640x480, got '" + text + "'");
  }
  if (w < 8 || h < 8 || w > 16384 || h > 16384) {
    throw UsageError("--resolution sides must be within 8..16384, got '" + text + "'");
  }
  return {w, h};
}

}  // namespace

ChannelSettings channel_settings_from(const Arguments& args) {
  ChannelSettings s;
  s.viewpoints = static_cast<std::size_t>(args.integer_or("viewpoints", 642, 12, 40962));
  try {
    (void)level_for_viewpoint_count(s.viewpoints);
  } catch (const Error& e) {
    throw UsageError(std::string("--viewpoints: ") + e.what());
  }
  if (const auto r = args.value("resolution")) {
    std::tie(s.visibility.width, s.visibility.height) = parse_resolution(*r);
  }
  const std::string input = args.value_or("input", "area");
  if (input == "area") {
    s.input = InputDistribution::area;
  } else if (input == "uniform") {
    s.input = InputDistribution::uniform;
  } else {
    throw UsageError("--input must be area or uniform, got '" + input + "'");
  }
  const std::string estimator = args.value_or("estimator", "image");
  if (estimator == "image") {
    s.visibility.estimator = Estimator::image;
  } else if (estimator == "object") {
    s.visibility.estimator = Estimator::object;
  } else {
    throw UsageError("--estimator must be image or object, got '" + estimator + "'");
  }
  s.visibility.object_samples = static_cast<int>(args.integer_or("samples", 16, 1, 4096));
  return s;
}

PreparedMesh prepare_mesh(const std::filesystem::path& path, const Arguments& args) {
  LoadOptions options;
  options.max_triangles =
      static_cast<std::size_t>(args.integer_or("max-triangles", 5'000'000, 1, 1'000'000'000));
  PreparedMesh prepared;
  prepared.path = path;
  prepared.loaded = load_mesh_file(path, options);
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
