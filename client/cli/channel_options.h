#pragma once
// Options shared by every subcommand that computes the viewpoint channel, and the mesh loading that
// precedes it: --viewpoints N, --resolution WxH, --input area|uniform, --estimator image|object,
// --samples K (object estimator), --max-triangles N. Parsed, with their limits, by the settings
// vocabulary of core (pipeline/settings_vocabulary.h) that the server shares.
#include <filesystem>
#include <set>
#include <string>

#include "arguments.h"
#include "channel/channel_analysis.h"
#include "mesh/bounding_sphere.h"
#include "mesh/load_mesh.h"
#include "pipeline/settings_vocabulary.h"

namespace vp::cli {

/// The value options above, to add to a command's own.
std::set<std::string> channel_value_options();
/// `base` plus the channel options.
std::set<std::string> with_channel_options(std::set<std::string> base);

/// Every shared setting the command was given, parsed and checked together (UsageError on a bad
/// one).
AnalysisSettings analysis_settings_from(const Arguments& args);

/// Settings from the options (defaults: 642 viewpoints, 640x480, area, image, 16 samples).
ChannelSettings channel_settings_from(const Arguments& args);

/// The help lines of the shared settings among `options` (a command's), in the vocabulary's
/// order: what `viewpoint COMMAND --help` prints.
std::string settings_help(const std::set<std::string>& options);

struct PreparedMesh {
  std::filesystem::path path;
  LoadedMesh loaded;  ///< as read and validated
  Mesh normalized;    ///< centred on its smallest enclosing sphere, radius 1
  BoundingSphere original_sphere;
};

/// Loads, validates and normalizes a mesh file (limit from --max-triangles).
PreparedMesh prepare_mesh(const std::filesystem::path& path, const Arguments& args);

/// Progress on stderr ("label 37%") when stderr is a terminal; a no-op callback otherwise.
ProgressCallback terminal_progress(const std::string& label);

/// Loads the mesh and computes its channel with the options' settings, showing progress.
ChannelAnalysis analyze_from_options(const PreparedMesh& mesh, const Arguments& args);

}  // namespace vp::cli
