#include "similarity_cli.h"

#include "similarity/sphere_weights.h"

namespace vp::cli {

std::set<std::string> similarity_value_options() {
  std::set<std::string> options = with_channel_options({"cache"});
  for (const auto& name : setting_value_names({SettingGroup::similarity})) options.insert(name);
  return options;
}

std::set<std::string> similarity_switches() {
  std::set<std::string> switches = setting_switch_names({SettingGroup::similarity});
  switches.insert("json");
  return switches;
}

SimilaritySettings similarity_settings_from(const Arguments& args) {
  return analysis_settings_from(args).similarity;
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
