#include "similarity/rotation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vp {

Matrix3 operator*(const Matrix3& a, const Matrix3& b) {
  Matrix3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      r.m[static_cast<std::size_t>(i * 3 + j)] =
          a(i, 0) * b(0, j) + a(i, 1) * b(1, j) + a(i, 2) * b(2, j);
    }
  }
  return r;
}

Vec3 operator*(const Matrix3& a, const Vec3& v) {
  return {a(0, 0) * v.x + a(0, 1) * v.y + a(0, 2) * v.z,
          a(1, 0) * v.x + a(1, 1) * v.y + a(1, 2) * v.z,
          a(2, 0) * v.x + a(2, 1) * v.y + a(2, 2) * v.z};
}

Matrix3 transpose(const Matrix3& a) {
  Matrix3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.m[static_cast<std::size_t>(i * 3 + j)] = a(j, i);
  }
  return r;
}

double determinant(const Matrix3& a) {
  return a(0, 0) * (a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1)) -
         a(0, 1) * (a(1, 0) * a(2, 2) - a(1, 2) * a(2, 0)) +
         a(0, 2) * (a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0));
}

Matrix3 rotation_z(double radians) {
  const double c = std::cos(radians), s = std::sin(radians);
  return Matrix3{{c, -s, 0, s, c, 0, 0, 0, 1}};
}

Matrix3 rotation_y(double radians) {
  const double c = std::cos(radians), s = std::sin(radians);
  return Matrix3{{c, 0, s, 0, 1, 0, -s, 0, c}};
}

Matrix3 rotation_about_axis(const Vec3& axis, double radians) {
  const Vec3 k = normalized(axis);
  const double c = std::cos(radians), s = std::sin(radians), t = 1 - c;
  return Matrix3{{t * k.x * k.x + c, t * k.x * k.y - s * k.z, t * k.x * k.z + s * k.y,
                  t * k.x * k.y + s * k.z, t * k.y * k.y + c, t * k.y * k.z - s * k.x,
                  t * k.x * k.z - s * k.y, t * k.y * k.z + s * k.x, t * k.z * k.z + c}};
}

Matrix3 thesis_rotation(double theta_degrees, double phi_degrees) {
  constexpr double to_radians = std::numbers::pi / 180.0;
  return rotation_z(theta_degrees * to_radians) * rotation_y(phi_degrees * to_radians);
}

Matrix3 mirror_z() {
  return Matrix3{{1, 0, 0, 0, 1, 0, 0, 0, -1}};
}

double rotation_angle_between(const Matrix3& a, const Matrix3& b) {
  const Matrix3 r = transpose(a) * b;
  const double cosine = std::clamp((r(0, 0) + r(1, 1) + r(2, 2) - 1) / 2, -1.0, 1.0);
  return std::acos(cosine) * 180.0 / std::numbers::pi;
}

Matrix3 rotation_from_quaternion(double w, double x, double y, double z) {
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  w /= n, x /= n, y /= n, z /= n;
  return Matrix3{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                  2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                  2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
}

}  // namespace vp
