#pragma once
// Rotations of the viewpoint sphere for registration (thesis 7.2): 3x3 matrices, the thesis's
// two-parameter family R_Z(theta) R_Y(phi), and the helpers the SO(3) search needs.
#include <array>

#include "common/vec3.h"

namespace vp {

/// Row-major 3x3 matrix; a rotation, or a rotation times a mirror when `det < 0`.
struct Matrix3 {
  std::array<double, 9> m{1, 0, 0, 0, 1, 0, 0, 0, 1};

  double operator()(int row, int column) const {
    return m[static_cast<std::size_t>(row * 3 + column)];
  }
};

Matrix3 operator*(const Matrix3& a, const Matrix3& b);
Vec3 operator*(const Matrix3& a, const Vec3& v);
Matrix3 transpose(const Matrix3& a);
double determinant(const Matrix3& a);

/// Rotation about Z by `radians` (right-handed).
Matrix3 rotation_z(double radians);
/// Rotation about Y by `radians` (right-handed).
Matrix3 rotation_y(double radians);
/// Rotation about the unit `axis` by `radians` (Rodrigues).
Matrix3 rotation_about_axis(const Vec3& axis, double radians);
/// The thesis's transform R_Z(theta) R_Y(phi), section 7.2 (angles in degrees).
Matrix3 thesis_rotation(double theta_degrees, double phi_degrees);
/// The reflection z -> -z (for registering mirror images).
Matrix3 mirror_z();
/// Angle in degrees of the rotation a^T b (0 when a = b); both proper or both improper.
double rotation_angle_between(const Matrix3& a, const Matrix3& b);
/// Rotation matrix of a unit quaternion (w, x, y, z).
Matrix3 rotation_from_quaternion(double w, double x, double y, double z);

}  // namespace vp
