#include "visibility/camera.h"

#include <cmath>

#include "common/error.h"

namespace vp {

Vec3 up_fallback(const Vec3& world_up) {
  // +-Z keep the +Y of the original camera; +-Y are the images of +-Z under the quarter turn about
  // X that takes +Z onto them; +-X (a quarter turn about Y) leave Y alone.
  const Vec3 a{std::abs(world_up.x), std::abs(world_up.y), std::abs(world_up.z)};
  if (a.y >= a.x && a.y >= a.z) return {0, 0, world_up.y > 0 ? -1.0 : 1.0};
  return {0, 1, 0};
}

Camera make_viewpoint_camera(const Vec3& eye, int width, int height, double enclosed_radius,
                             const Vec3& world_up) {
  const double distance = norm(eye);
  if (width < 1 || height < 1 || width > 16384 || height > 16384) {
    throw Error(ErrorCode::invalid_argument, "image resolution must be within 1..16384 per side");
  }
  if (!(distance > enclosed_radius)) {
    throw Error(ErrorCode::invalid_argument, "the camera must be outside the enclosed sphere");
  }
  Camera c;
  c.eye = eye;
  c.width = width;
  c.height = height;
  c.forward = -eye / distance;
  const Vec3 up = normalized(world_up);
  const Vec3 image_up = std::abs(dot(c.forward, up)) > 0.999 ? up_fallback(up) : up;
  c.right = normalized(cross(c.forward, image_up));
  c.up = cross(c.right, c.forward);
  // The vertical half field of view just encloses the sphere: sin(half) = r / d.
  const double half_height = std::tan(std::asin(enclosed_radius / distance));
  c.pixel_size = 2.0 * half_height / height;
  return c;
}

Vec3 pixel_direction(const Camera& c, int column, int row) {
  const double x = (column + 0.5 - 0.5 * c.width) * c.pixel_size;
  const double y = (0.5 * c.height - row - 0.5) * c.pixel_size;
  return c.forward + c.right * x + c.up * y;
}

namespace {

// Solid angle of the plane rectangle [0,x] x [0,y] at distance 1 (one corner at the foot point).
double corner_solid_angle(double x, double y) {
  return std::atan(x * y / std::sqrt(1.0 + x * x + y * y));
}

}  // namespace

double image_solid_angle(const Camera& c) {
  const double x = 0.5 * c.width * c.pixel_size, y = 0.5 * c.height * c.pixel_size;
  return 4.0 * corner_solid_angle(x, y);
}

std::vector<float> pixel_solid_angles(const Camera& c) {
  std::vector<float> omega(static_cast<std::size_t>(c.width) * c.height);
  for (int row = 0; row < c.height; ++row) {
    const double y1 = (0.5 * c.height - row) * c.pixel_size;
    const double y0 = y1 - c.pixel_size;
    for (int column = 0; column < c.width; ++column) {
      const double x0 = (column - 0.5 * c.width) * c.pixel_size;
      const double x1 = x0 + c.pixel_size;
      const double w = corner_solid_angle(x1, y1) - corner_solid_angle(x0, y1) -
                       corner_solid_angle(x1, y0) + corner_solid_angle(x0, y0);
      omega[static_cast<std::size_t>(row) * c.width + column] = static_cast<float>(w);
    }
  }
  return omega;
}

}  // namespace vp
