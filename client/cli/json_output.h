#pragma once
// JSON pieces shared by subcommands' --json output.
#include <nlohmann/json.hpp>

#include "channel_options.h"

namespace vp::cli {

nlohmann::json vec3_json(const Vec3& v);
/// {"triangles","vertices","area","degenerate_dropped","format"} of the mesh as loaded.
nlohmann::json mesh_json(const PreparedMesh& mesh);
/// {"viewpoints","resolution":[w,h],"input","estimator","samples","sphere_radius"}.
nlohmann::json settings_json(const ChannelSettings& settings);
/// Prints the document to stdout, one line.
void print_json(const nlohmann::json& document);

}  // namespace vp::cli
