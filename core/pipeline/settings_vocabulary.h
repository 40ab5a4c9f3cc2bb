#pragma once
// The settings the command line and the server share, each with its one parser and its limits in
// one table: how a mesh is loaded (--max-triangles), how its channel is computed (--viewpoints,
// --resolution, --input, --estimator, --samples) and how descriptors are compared (--search,
// --bands, --weights, --alpha, --normalization, --rotation, --mirror; the thesis grid's --step and
// --interpolation). `viewpoint` and `viewpoint-server` parse them here and print their ranges
// from here (--help), so the two cannot disagree.
#include <cstddef>
#include <initializer_list>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>

#include "channel/channel_analysis.h"
#include "mesh/load_mesh.h"
#include "similarity/dissimilarity.h"

namespace vp {

/// The limits every parser checks against, in one place.
namespace setting_limits {
inline constexpr int max_sphere_level = 4;  ///< 2562 viewpoints
inline constexpr int min_resolution = 8, max_resolution = 8192;
inline constexpr int min_samples = 1, max_samples = 4096;
inline constexpr long long min_triangles = 1, max_triangles = 1'000'000'000;
inline constexpr int min_bands = 1;  ///< at most max_fitted_band(viewpoints)
inline constexpr double min_step = 0.5, max_step = 90;
}  // namespace setting_limits

/// Everything the shared settings set, and which of them were given.
struct AnalysisSettings {
  LoadOptions load;
  ChannelSettings channel;
  SimilaritySettings similarity;
  std::set<std::string> given;  ///< names applied so far
};

/// What a setting is about: loading the mesh, computing its channel, comparing descriptors.
enum class SettingGroup { load, channel, similarity };

struct SettingSpec {
  const char* name;     ///< the option without its dashes, e.g. "viewpoints"
  const char* value;    ///< the value's placeholder, e.g. "N"; nullptr for a switch
  const char* meaning;  ///< what it sets, one phrase
  SettingGroup group;
  bool server;  ///< a setting of viewpoint-server too (not only of the command line)
};

/// Every shared setting, in the order --help lists them.
std::span<const SettingSpec> shared_settings();
/// The setting of that name, or nullptr.
const SettingSpec* find_setting(std::string_view name);
/// The names of the value settings and of the switches of some groups (for declaring a
/// command's options).
std::set<std::string> setting_value_names(std::initializer_list<SettingGroup> groups);
std::set<std::string> setting_switch_names(std::initializer_list<SettingGroup> groups);

/// Parses one setting's value (empty for a switch) into `settings` and records it as given.
/// Throws Error(invalid_argument) naming the option, its value and the accepted range.
void apply_setting(AnalysisSettings& settings, std::string_view name, std::string_view value);

/// Checks what depends on several settings (the bands a sphere determines, options of the thesis
/// grid, --alpha against --weights, ...) and settles what follows from others (the thesis grid
/// turns each sphere on its own unless --rotation says otherwise). Throws invalid_argument.
void finish_settings(AnalysisSettings& settings);

/// The accepted values and the default: "12, 42, 162, 642 or 2562 (default 642)".
std::string setting_range(const SettingSpec& spec);
/// "--viewpoints N: viewpoints on the sphere, 12, 42, 162, 642 or 2562 (default 642)".
std::string setting_help(const SettingSpec& spec);

}  // namespace vp
