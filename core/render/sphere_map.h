#pragma once
// A measure on the viewpoint sphere as a picture: two orthographic views of the sphere, from -Y and
// from +Y with Z up as the thesis's figures show them (for another up axis, the same views turned
// with it: from the front and the back, up at the top), coloured red for the best and blue for the
// worst values in the measure's sense, interpolated over the icosphere faces, with marked
// viewpoints.
#include <cstdint>
#include <span>

#include "render/image.h"
#include "sphere/viewpoint_sphere.h"

namespace vp {

enum class MeasureSense { lower_is_better, higher_is_better };

/// #N `values` on `sphere`, `size` pixels per view (the image is 2*size x size); `marked` ids get
/// dots; `up` (unit) points up in both views.
Image render_sphere_map(const ViewpointSphere& sphere, std::span<const double> values,
                        MeasureSense sense, std::span<const std::uint32_t> marked = {},
                        int size = 320, const Vec3& up = {0, 0, 1});

}  // namespace vp
