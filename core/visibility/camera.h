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

/// The camera at `eye` looking at the origin. Image up is `world_up` (unit) projected onto the
/// image plane or, when looking along it, up_fallback(world_up). The visibility of the channel
/// keeps +Z; pictures pass the model's up axis.
Camera make_viewpoint_camera(const Vec3& eye, int width, int height, double enclosed_radius = 1.0,
                             const Vec3& world_up = {0, 0, 1});

/// The image up of a camera that looks along the unit `world_up`: the picture's up axis turned
/// as +Z would be turned onto `world_up` (+Y for +-Z and +-X, -Z for +Y, +Z for -Y), so a view
/// from straight above shows the model's back at the top whatever its up axis.
Vec3 up_fallback(const Vec3& world_up);

/// Unnormalized direction through the centre of pixel (column, row).
Vec3 pixel_direction(const Camera& camera, int column, int row);

/// Exact solid angle of the whole image rectangle at the eye.
double image_solid_angle(const Camera& camera);

/// Exact solid angle subtended at the eye by each pixel, row-major (#width*#height), steradians.
std::vector<float> pixel_solid_angles(const Camera& camera);

}  // namespace vp
