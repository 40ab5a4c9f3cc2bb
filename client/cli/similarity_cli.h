#pragma once
// What `compare`, `map` and `eval` share: the similarity options, descriptors of mesh files through
// the optional --cache, and their JSON.
//   --search so3|thesis, --bands L (so3), --step DEG and --interpolation nearest|barycentric
//   (thesis grid), --mirror, --rotation shared|each (--shared-rotation = shared), --weights
//   name:w,... or --alpha A (the thesis's alpha VMI + (1 - alpha) saliency), --normalization
//   none|sphere_mean|sphere_zscore|collection_mean, --cache FILE, plus the channel options.
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "channel_options.h"
#include "json_output.h"
#include "similarity/compute_descriptor.h"
#include "similarity/descriptor_cache.h"
#include "similarity/dissimilarity.h"
#include "similarity/sphere_weights.h"

namespace vp::cli {

std::set<std::string> similarity_value_options();
std::set<std::string> similarity_switches();

SimilaritySettings similarity_settings_from(const Arguments& args);
nlohmann::json similarity_settings_json(const SimilaritySettings& s);

/// {"matrix":[9], "mirrored", "angle" (degrees from identity)} and, on the thesis grid, "theta",
/// "phi".
nlohmann::json rotation_json(const Registration& r, const SimilaritySettings& s);

/// Descriptors of the files (same order), from the --cache file when it holds them with every
/// sphere; the cache is saved after each computed descriptor, so an interrupted run resumes.
std::vector<Descriptor> descriptors_of_files(const std::vector<std::filesystem::path>& paths,
                                             const Arguments& args);

/// The sphere level of the descriptors' settings (for the registration plan).
int sphere_level_of(const Arguments& args);

}  // namespace vp::cli
