#pragma once
// Procedural meshes the tests and the samples make themselves (no files needed).
#include "mesh/mesh.h"

namespace vp {

/// Axis-aligned cube of half-size `half`, each face split into 2 triangles (12 triangles).
Mesh make_cube(double half = 1.0);
/// Box with half-sizes (hx, hy, hz), each face an n x n grid (12 n^2 triangles).
Mesh make_box(double hx, double hy, double hz, int n = 1);
/// Geodesic sphere: icosahedron subdivided `level` times, radius r (20 * 4^level triangles).
Mesh make_icosphere(int level, double radius = 1.0);
/// Torus around Z with major radius R, minor radius r, u x v segments.
Mesh make_torus(double major_radius, double minor_radius, int u_segments, int v_segments);
/// Closed cylinder along Z (radius r, height h, `segments` around).
Mesh make_cylinder(double radius, double height, int segments);
/// An open-top cup: a cylinder with a bottom, a wall of thickness `wall`, and an inner cavity (a
/// cavity test shape: the inside is more occluded than the outside).
Mesh make_cup(double radius, double height, double wall, int segments);
/// Appends b to a (indices of b shifted).
void append_mesh(Mesh& a, const Mesh& b);
/// Translates every vertex.
void translate_mesh(Mesh& mesh, const Vec3& offset);

}  // namespace vp
