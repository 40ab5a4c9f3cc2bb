#pragma once
// Which way is up in a model's pictures: thumbnails, best-view pictures, contact sheets, sphere
// maps and the web viewer draw the model with this axis pointing up. Descriptors never depend on
// it (the channel is computed on the sphere of viewpoints, whatever way the model stands).
#include <optional>
#include <string>
#include <string_view>

#include "common/vec3.h"

namespace vp {

enum class UpAxis { plus_x, minus_x, plus_y, minus_y, plus_z, minus_z };

/// "+X", "-X", "+Y", "-Y", "+Z" or "-Z" (case-insensitive; no sign means +); nullopt otherwise.
std::optional<UpAxis> parse_up_axis(std::string_view text);

/// The canonical name, "+Y" etc.
std::string up_axis_name(UpAxis axis);

/// The unit vector of the axis.
Vec3 up_vector(UpAxis axis);

/// The convention of a mesh format (an extension, lowercase): STL +Z as 3D-printing tools write
/// it; glTF/GLB +Y by its specification; OBJ, PLY, OFF +Y as common exporters write them.
UpAxis format_up_axis(std::string_view format);

/// The words every caller shows when an up axis is not one of the six.
inline constexpr const char* up_axis_choices = "+X, -X, +Y, -Y, +Z or -Z";

}  // namespace vp
