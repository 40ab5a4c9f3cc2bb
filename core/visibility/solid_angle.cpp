#include <cmath>

#include "visibility/visibility.h"

namespace vp {

double triangle_solid_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
  // Van Oosterom & Strackee: tan(omega/2) = |a.(b x c)| / (|a||b||c| + (a.b)|c| + (a.c)|b| +
  // (b.c)|a|).
  const double la = norm(a), lb = norm(b), lc = norm(c);
  const double numerator = std::abs(dot(a, cross(b, c)));
  const double denominator = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
  double omega = 2.0 * std::atan2(numerator, denominator);
  if (omega < 0) omega += 4.0 * M_PI;
  return omega;
}

}  // namespace vp
