#pragma once
// The exact smallest enclosing sphere of a point set, and normalization to the unit sphere.
#include <span>

#include "common/vec3.h"
#include "mesh/mesh.h"

namespace vp {

struct BoundingSphere {
  Vec3 center;
  double radius = 0;
};

/// The smallest sphere enclosing all points (Welzl's algorithm, expected linear time;
/// deterministic).
BoundingSphere minimal_enclosing_sphere(std::span<const Vec3> points);

/// The mesh translated so that its smallest enclosing sphere is centred at the origin and scaled to
/// radius 1. `sphere_out`, if given, receives the original sphere.
Mesh normalize_to_unit_sphere(const Mesh& mesh, BoundingSphere* sphere_out = nullptr);

}  // namespace vp
