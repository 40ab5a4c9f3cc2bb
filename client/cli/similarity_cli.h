#pragma once
// What `compare`, `map` and `eval` share: the similarity options, descriptors of mesh files through
// the optional --cache, and their JSON.
//   --search thesis|so3, --step DEG (thesis grid), --interpolation nearest|barycentric, --mirror,
//   --shared-rotation, --alpha A, --normalization none|sphere_mean|sphere_zscore|collection_mean,
//   --cache FILE, plus the channel options (channel_options.h).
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

namespace vp::cli {

inline std::set<std::string> similarity_value_options() {
  return with_channel_options(
      {"search", "step", "interpolation", "alpha", "normalization", "cache"});
}

inline std::set<std::string> similarity_switches() {
  return {"mirror", "shared-rotation", "json"};
}

inline const char* to_string(ScaleNormalization n) {
  switch (n) {
    case ScaleNormalization::none:
      return "none";
    case ScaleNormalization::sphere_mean:
      return "sphere_mean";
    case ScaleNormalization::sphere_zscore:
      return "sphere_zscore";
    case ScaleNormalization::collection_mean:
      return "collection_mean";
  }
  return "none";
}

inline SimilaritySettings similarity_settings_from(const Arguments& args) {
  SimilaritySettings s;
  const std::string search = args.value_or("search", "thesis");
  if (search == "thesis") {
    s.registration.search = RotationSearch::thesis_grid;
  } else if (search == "so3") {
    s.registration.search = RotationSearch::so3;
  } else {
    throw UsageError("--search must be thesis or so3, got '" + search + "'");
  }
  s.registration.step_degrees = args.number_or("step", 5, 0.5, 90);
  const std::string interpolation = args.value_or("interpolation", "nearest");
  if (interpolation == "nearest") {
    s.registration.interpolation = Interpolation::nearest;
  } else if (interpolation == "barycentric") {
    s.registration.interpolation = Interpolation::barycentric;
  } else {
    throw UsageError("--interpolation must be nearest or barycentric, got '" + interpolation + "'");
  }
  s.registration.mirror = args.has("mirror");
  s.shared_rotation = args.has("shared-rotation");
  s.alpha = args.number_or("alpha", 0.5, 0, 1);
  const std::string normalization = args.value_or("normalization", to_string(s.normalization));
  bool known = false;
  for (auto n : {ScaleNormalization::none, ScaleNormalization::sphere_mean,
                 ScaleNormalization::sphere_zscore, ScaleNormalization::collection_mean}) {
    if (normalization == to_string(n)) s.normalization = n, known = true;
  }
  if (!known) {
    throw UsageError(
        "--normalization must be none, sphere_mean, sphere_zscore or collection_mean, got '" +
        normalization + "'");
  }
  return s;
}

inline nlohmann::json similarity_settings_json(const SimilaritySettings& s) {
  return {{"search", s.registration.search == RotationSearch::so3 ? "so3" : "thesis"},
          {"step", s.registration.step_degrees},
          {"interpolation",
           s.registration.interpolation == Interpolation::nearest ? "nearest" : "barycentric"},
          {"mirror", s.registration.mirror},
          {"shared_rotation", s.shared_rotation},
          {"alpha", s.alpha},
          {"normalization", to_string(s.normalization)}};
}

/// {"theta","phi" (thesis grid), "mirrored", "matrix":[9], "angle" (degrees from identity)}.
inline nlohmann::json rotation_json(const Registration& r, const SimilaritySettings& s) {
  nlohmann::json j = {{"matrix", r.rotation.m},
                      {"mirrored", determinant(r.rotation) < 0},
                      {"angle", rotation_angle_between(Matrix3{}, determinant(r.rotation) < 0
                                                                      ? r.rotation * mirror_z()
                                                                      : r.rotation)}};
  if (s.registration.search == RotationSearch::thesis_grid) {
    j["theta"] = r.nearest.theta_degrees;
    j["phi"] = r.nearest.phi_degrees;
  }
  return j;
}

/// Descriptors of the files (same order), from the --cache file when it holds them; the cache is
/// saved after each computed descriptor, so an interrupted run resumes where it stopped.
inline std::vector<Descriptor> descriptors_of_files(const std::vector<std::filesystem::path>& paths,
                                                    const Arguments& args) {
  const ChannelSettings settings = channel_settings_from(args);
  std::optional<DescriptorCache> cache;
  if (const auto file = args.value("cache")) cache.emplace(*file);
  std::vector<Descriptor> descriptors;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const std::uint64_t hash = cache ? file_content_hash(paths[i]) : 0;
    if (cache) {
      if (auto found = cache->find(hash, settings)) {
        descriptors.push_back(std::move(*found));
        continue;
      }
    }
    const PreparedMesh mesh = prepare_mesh(paths[i], args);
    const std::string label =
        "descriptor " + std::to_string(i + 1) + "/" + std::to_string(paths.size());
    descriptors.push_back(compute_descriptor(mesh.normalized, settings, terminal_progress(label)));
    if (cache) {
      cache->insert(hash, descriptors.back());
      cache->save();
    }
  }
  return descriptors;
}

/// The sphere level of the descriptors' settings (for the registration plan).
inline int sphere_level_of(const Arguments& args) {
  return level_for_viewpoint_count(channel_settings_from(args).viewpoints);
}

}  // namespace vp::cli
