#include "similarity_cli.h"

#include "similarity/sphere_weights.h"
#include "similarity/spherical_harmonic_fit.h"

namespace vp::cli {

std::set<std::string> similarity_value_options() {
  return with_channel_options({"search", "step", "interpolation", "alpha", "weights",
                               "normalization", "cache", "bands", "rotation"});
}

std::set<std::string> similarity_switches() {
  return {"mirror", "shared-rotation", "json"};
}

SimilaritySettings similarity_settings_from(const Arguments& args) {
  SimilaritySettings s;
  const std::string search = args.value_or("search", "so3");
  if (search == "thesis") {
    s.registration.search = RotationSearch::thesis_grid;
  } else if (search != "so3") {
    throw UsageError("--search must be so3 or thesis, got '" + search + "'");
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
  if (s.registration.search == RotationSearch::so3 &&
      (args.has("step") || args.has("interpolation"))) {
    throw UsageError("--step and --interpolation belong to --search thesis");
  }
  s.registration.mirror = args.has("mirror");
  if (const auto rotation = args.value("rotation")) {
    if (*rotation != "shared" && *rotation != "each") {
      throw UsageError("--rotation must be shared or each, got '" + *rotation + "'");
    }
    s.shared_rotation = *rotation == "shared";
  }
  if (args.has("shared-rotation")) s.shared_rotation = true;
  if (args.has("alpha") && args.has("weights")) {
    throw UsageError("--alpha and --weights exclude each other");
  }
  if (args.has("alpha")) s.weights = thesis_weights(args.number_or("alpha", 0.5, 0, 1));
  if (const auto weights = args.value("weights")) s.weights = parse_sphere_weights(*weights);
  const std::string normalization = args.value_or("normalization", to_string(s.normalization));
  const auto known = scale_normalization_from_name(normalization);
  if (!known) {
    throw UsageError(
        "--normalization must be none, sphere_mean, sphere_zscore or collection_mean, got '" +
        normalization + "'");
  }
  s.normalization = *known;
  const std::size_t viewpoints = channel_settings_from(args).viewpoints;
  s.bands = static_cast<int>(
      args.integer_or("bands", 0, 1, max_fitted_band(viewpoints)));  // 0: the default
  if (args.has("bands") && s.registration.search != RotationSearch::so3) {
    throw UsageError("--bands belongs to --search so3");
  }
  return s;
}

nlohmann::json similarity_settings_json(const SimilaritySettings& s) {
  nlohmann::json weights = nlohmann::json::object();
  for (const auto& w : s.weights) {
    if (w.weight > 0) weights[sphere_name(w.kind)] = w.weight;
  }
  nlohmann::json j = {{"search", s.registration.search == RotationSearch::so3 ? "so3" : "thesis"},
                      {"mirror", s.registration.mirror},
                      {"rotation", s.shared_rotation ? "shared" : "each"},
                      {"weights", weights},
                      {"normalization", to_string(s.normalization)}};
  if (s.registration.search == RotationSearch::so3) {
    j["bands"] = s.bands;
  } else {
    j["step"] = s.registration.step_degrees;
    j["interpolation"] =
        s.registration.interpolation == Interpolation::nearest ? "nearest" : "barycentric";
  }
  return j;
}

nlohmann::json rotation_json(const Registration& r, const SimilaritySettings& s) {
  const bool mirrored = determinant(r.rotation) < 0;
  nlohmann::json j = {{"matrix", r.rotation.m},
                      {"mirrored", mirrored},
                      {"angle", rotation_angle_between(
                                    Matrix3{}, mirrored ? r.rotation * mirror_z() : r.rotation)}};
  if (s.registration.search == RotationSearch::thesis_grid) {
    j["theta"] = r.nearest.theta_degrees;
    j["phi"] = r.nearest.phi_degrees;
  }
  return j;
}

std::vector<Descriptor> descriptors_of_files(const std::vector<std::filesystem::path>& paths,
                                             const Arguments& args) {
  const ChannelSettings settings = channel_settings_from(args);
  std::optional<DescriptorCache> cache;
  if (const auto file = args.value("cache")) cache.emplace(*file);
  auto complete = [](const Descriptor& d) {
    for (SphereKind kind : all_sphere_kinds) {
      if (!d.has(kind)) return false;
    }
    return true;
  };
  std::vector<Descriptor> descriptors;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const std::uint64_t hash = cache ? file_content_hash(paths[i]) : 0;
    if (cache) {
      if (auto found = cache->find(hash, settings); found && complete(*found)) {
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

int sphere_level_of(const Arguments& args) {
  return level_for_viewpoint_count(channel_settings_from(args).viewpoints);
}

}  // namespace vp::cli
