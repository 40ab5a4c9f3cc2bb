#pragma once
// The pinhole camera of every viewpoint: at the viewpoint, looking at the origin, with a vertical
// field of view that just encloses the unit sphere (half-angle asin(1/|v|)), square pixels.
#include <cstdint>
#include <vector>

#include "common/vec3.h"

namespace vp {

struct Camera {
  Vec3 eye;
  Vec3 forward;  ///< unit, towards the origin
  Vec3 right;    ///< unit, image +x
  Vec3 up;       ///< unit, image +y (rows go down: row 0 is the top)
  int width = 640;
  int height = 480;
  double pixel_size = 0;  ///< side of a pixel on the image plane at distance 1 from the eye
};

/// The camera at `eye` looking at the origin. Up is world +Z projected, or +Y when looking along Z.
Camera make_viewpoint_camera(const Vec3& eye, int width, int height, double enclosed_radius = 1.0);

/// Unnormalized direction through the centre of pixel (column, row).
Vec3 pixel_direction(const Camera& camera, int column, int row);

/// Exact solid angle of the whole image rectangle at the eye.
double image_solid_angle(const Camera& camera);

/// Exact solid angle subtended at the eye by each pixel, row-major (#width*#height), steradians.
std::vector<float> pixel_solid_angles(const Camera& camera);

}  // namespace vp
