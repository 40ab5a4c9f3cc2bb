#pragma once
// Which triangles of make_cup face its cavity (inner wall and floor) and which face outwards.
#include <cmath>
#include <vector>

#include "mesh/mesh.h"

namespace vp::test {

enum class CupRegion { cavity, outside, other };

/// For a cup of make_cup(radius, height, wall, ...) along +Z, before normalization.
inline std::vector<CupRegion> cup_regions(const Mesh& cup, double radius, double wall) {
  std::vector<CupRegion> regions(cup.triangles.size(), CupRegion::other);
  for (std::size_t t = 0; t < cup.triangles.size(); ++t) {
    const Vec3 c = triangle_centroid(cup, t);
    const Vec3 n = triangle_normal(cup, t);
    const double r = std::hypot(c.x, c.y);
    const double radial = r > 0 ? (n.x * c.x + n.y * c.y) / r : 0.0;
    if (n.z > 0.9 && std::abs(c.z - wall) < 1e-9) {
      regions[t] = CupRegion::cavity;  // floor of the cavity
    } else if (radial < -0.9 && r < radius - 0.5 * wall) {
      regions[t] = CupRegion::cavity;  // inner wall
    } else if (radial > 0.9 && r > radius - 0.5 * wall) {
      regions[t] = CupRegion::outside;  // outer wall
    }
  }
  return regions;
}

/// Mean of per-triangle values over a region.
inline double region_mean(const std::vector<double>& values, const std::vector<CupRegion>& regions,
                          CupRegion region) {
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t t = 0; t < values.size(); ++t) {
    if (regions[t] != region) continue;
    sum += values[t];
    ++count;
  }
  return count > 0 ? sum / static_cast<double>(count) : std::nan("");
}

}  // namespace vp::test
