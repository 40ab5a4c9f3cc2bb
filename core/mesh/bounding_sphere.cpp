// This work is based on: E. Welzl, "Smallest enclosing disks (balls and ellipsoids)", 1991, in its
// iterative move-to-front form (as in B. Gaertner's Miniball), on a fixed-seed shuffle.
#include "mesh/bounding_sphere.h"

#include <algorithm>
#include <array>
#include <optional>
#include <random>
#include <tuple>

#include "common/error.h"

namespace vp {

namespace {

// Smallest sphere through up to four boundary points (circumsphere of the simplex they span).
std::optional<BoundingSphere> sphere_through(std::span<const Vec3> support) {
  switch (support.size()) {
    case 0:
      return BoundingSphere{{}, -1};
    case 1:
      return BoundingSphere{support[0], 0};
    case 2: {
      const Vec3 c = (support[0] + support[1]) * 0.5;
      return BoundingSphere{c, norm(support[0] - c)};
    }
    case 3: {
      const Vec3 a = support[1] - support[0];
      const Vec3 b = support[2] - support[0];
      const Vec3 axb = cross(a, b);
      const double d = 2.0 * squared_norm(axb);
      if (d <= 1e-300) return std::nullopt;
      const Vec3 offset = (cross(axb, a) * squared_norm(b) + cross(b, axb) * squared_norm(a)) / d;
      return BoundingSphere{support[0] + offset, norm(offset)};
    }
    case 4: {
      const Vec3 a = support[1] - support[0];
      const Vec3 b = support[2] - support[0];
      const Vec3 c = support[3] - support[0];
      const double det = 2.0 * dot(a, cross(b, c));
      if (std::abs(det) <= 1e-300) return std::nullopt;
      const Vec3 offset = (cross(b, c) * squared_norm(a) + cross(c, a) * squared_norm(b) +
                           cross(a, b) * squared_norm(c)) /
                          det;
      return BoundingSphere{support[0] + offset, norm(offset)};
    }
    default:
      return std::nullopt;
  }
}

bool contains(const BoundingSphere& s, const Vec3& p) {
  if (s.radius < 0) return false;
  const double slack = 1e-12 * std::max(1.0, s.radius);
  return norm(p - s.center) <= s.radius + slack;
}

// Welzl with an explicit support set; `points` is shuffled, n bounded, recursion depth <= 4
// boundary levels deep times n (iterative over the prefix).
BoundingSphere welzl(std::vector<Vec3>& points, std::size_t n, std::vector<Vec3>& support) {
  auto base = sphere_through(support);
  BoundingSphere sphere = base.value_or(BoundingSphere{{}, -1});
  if (support.size() == 4) return sphere;
  for (std::size_t i = 0; i < n; ++i) {
    if (contains(sphere, points[i])) continue;
    support.push_back(points[i]);
    auto candidate = sphere_through(support);
    if (!candidate) {
      support.pop_back();  // degenerate (cospherical/collinear) boundary: point already on it
      continue;
    }
    sphere = welzl(points, i, support);
    support.pop_back();
    // Move to front keeps the expected running time linear.
    std::rotate(points.begin(), points.begin() + static_cast<std::ptrdiff_t>(i),
                points.begin() + static_cast<std::ptrdiff_t>(i) + 1);
  }
  return sphere;
}

}  // namespace

BoundingSphere minimal_enclosing_sphere(std::span<const Vec3> points) {
  if (points.empty()) throw Error(ErrorCode::bad_input, "no points to enclose");
  std::vector<Vec3> shuffled(points.begin(), points.end());
  std::sort(shuffled.begin(), shuffled.end(), [](const Vec3& a, const Vec3& b) {
    return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
  });
  shuffled.erase(std::unique(shuffled.begin(), shuffled.end()), shuffled.end());
  std::mt19937_64 rng(0x5eed);
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  std::vector<Vec3> support;
  support.reserve(4);
  BoundingSphere sphere = welzl(shuffled, shuffled.size(), support);
  // Round-off can leave a point a hair outside; grow to contain every point exactly.
  for (const auto& p : points) sphere.radius = std::max(sphere.radius, norm(p - sphere.center));
  return sphere;
}

Mesh normalize_to_unit_sphere(const Mesh& mesh, BoundingSphere* sphere_out) {
  const BoundingSphere sphere = minimal_enclosing_sphere(mesh.vertices);
  if (!(sphere.radius > 0)) throw Error(ErrorCode::bad_input, "mesh has zero extent");
  Mesh out = mesh;
  const double scale = 1.0 / sphere.radius;
  for (auto& v : out.vertices) v = (v - sphere.center) * scale;
  if (sphere_out) *sphere_out = sphere;
  return out;
}

}  // namespace vp
