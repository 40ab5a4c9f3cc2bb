#include "mesh/procedural.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "common/error.h"

namespace vp {

namespace {

std::uint32_t add_vertex(Mesh& mesh, const Vec3& p) {
  mesh.vertices.push_back(p);
  return static_cast<std::uint32_t>(mesh.vertices.size() - 1);
}

// A grid face: corner + s*u + t*v for s,t in [0,1], n x n quads, normal along u x v.
void add_grid(Mesh& mesh, const Vec3& corner, const Vec3& u, const Vec3& v, int n) {
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i)
      add_vertex(mesh, corner + u * (double(i) / n) + v * (double(j) / n));
  }
  const auto at = [&](int i, int j) { return base + static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
}

// Merges vertices at identical positions (grids share their borders).
Mesh weld(const Mesh& mesh) {
  Mesh out;
  std::map<std::tuple<double, double, double>, std::uint32_t> index;
  std::vector<std::uint32_t> remap(mesh.vertices.size());
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const auto& p = mesh.vertices[v];
    auto [it, inserted] = index.try_emplace({p.x + 0.0, p.y + 0.0, p.z + 0.0},
                                            static_cast<std::uint32_t>(out.vertices.size()));
    if (inserted) out.vertices.push_back(p);
    remap[v] = it->second;
  }
  for (auto t : mesh.triangles) {
    for (auto& i : t) i = remap[i];
    out.triangles.push_back(t);
  }
  return out;
}

// A ring of `segments` points at radius r, height z.
std::vector<std::uint32_t> add_ring(Mesh& mesh, double r, double z, int segments) {
  std::vector<std::uint32_t> ring;
  for (int i = 0; i < segments; ++i) {
    const double a = 2 * std::numbers::pi * i / segments;
    ring.push_back(add_vertex(mesh, {r * std::cos(a), r * std::sin(a), z}));
  }
  return ring;
}

// Quads between two rings; `outward` chooses the orientation.
void connect_rings(Mesh& mesh, const std::vector<std::uint32_t>& lower,
                   const std::vector<std::uint32_t>& upper, bool outward) {
  const std::size_t n = lower.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (outward) {
      mesh.triangles.push_back({lower[i], lower[j], upper[j]});
      mesh.triangles.push_back({lower[i], upper[j], upper[i]});
    } else {
      mesh.triangles.push_back({lower[i], upper[j], lower[j]});
      mesh.triangles.push_back({lower[i], upper[i], upper[j]});
    }
  }
}

// A disk fan at the ring's height; `up` chooses the normal's direction.
void cap_ring(Mesh& mesh, const std::vector<std::uint32_t>& ring, double z, bool up) {
  const std::uint32_t centre = add_vertex(mesh, {0, 0, z});
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (up) {
      mesh.triangles.push_back({centre, ring[i], ring[j]});
    } else {
      mesh.triangles.push_back({centre, ring[j], ring[i]});
    }
  }
}

}  // namespace

Mesh make_box(double hx, double hy, double hz, int n) {
  if (n < 1) throw Error(ErrorCode::invalid_argument, "box grid must be at least 1");
  Mesh m;
  add_grid(m, {-hx, -hy, -hz}, {0, 2 * hy, 0}, {2 * hx, 0, 0}, n);  // -z
  add_grid(m, {-hx, -hy, hz}, {2 * hx, 0, 0}, {0, 2 * hy, 0}, n);   // +z
  add_grid(m, {-hx, -hy, -hz}, {2 * hx, 0, 0}, {0, 0, 2 * hz}, n);  // -y
  add_grid(m, {-hx, hy, -hz}, {0, 0, 2 * hz}, {2 * hx, 0, 0}, n);   // +y
  add_grid(m, {-hx, -hy, -hz}, {0, 0, 2 * hz}, {0, 2 * hy, 0}, n);  // -x
  add_grid(m, {hx, -hy, -hz}, {0, 2 * hy, 0}, {0, 0, 2 * hz}, n);   // +x
  return weld(m);
}

Mesh make_cube(double half) {
  return make_box(half, half, half, 1);
}

Mesh make_icosphere(int level, double radius) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  Mesh m;
  for (const Vec3& p : {Vec3{-1, t, 0}, Vec3{1, t, 0}, Vec3{-1, -t, 0}, Vec3{1, -t, 0},
                        Vec3{0, -1, t}, Vec3{0, 1, t}, Vec3{0, -1, -t}, Vec3{0, 1, -t},
                        Vec3{t, 0, -1}, Vec3{t, 0, 1}, Vec3{-t, 0, -1}, Vec3{-t, 0, 1}}) {
    m.vertices.push_back(normalized(p));
  }
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    Mesh next;
    next.vertices = m.vertices;
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      auto [it, inserted] = mid.try_emplace(std::minmax(a, b), 0);
      if (inserted) it->second = add_vertex(next, normalized(m.vertices[a] + m.vertices[b]));
      return it->second;
    };
    for (const auto& f : m.triangles) {
      const auto ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      next.triangles.push_back({f[0], ab, ca});
      next.triangles.push_back({f[1], bc, ab});
      next.triangles.push_back({f[2], ca, bc});
      next.triangles.push_back({ab, bc, ca});
    }
    m = std::move(next);
  }
  for (auto& v : m.vertices) v *= radius;
  return m;
}

Mesh make_torus(double major_radius, double minor_radius, int u_segments, int v_segments) {
  if (u_segments < 3 || v_segments < 3)
    throw Error(ErrorCode::invalid_argument, "torus needs >= 3 segments");
  Mesh m;
  for (int i = 0; i < u_segments; ++i) {
    const double u = 2 * std::numbers::pi * i / u_segments;
    for (int j = 0; j < v_segments; ++j) {
      const double v = 2 * std::numbers::pi * j / v_segments;
      const double r = major_radius + minor_radius * std::cos(v);
      add_vertex(m, {r * std::cos(u), r * std::sin(u), minor_radius * std::sin(v)});
    }
  }
  const auto at = [&](int i, int j) {
    return static_cast<std::uint32_t>((i % u_segments) * v_segments + (j % v_segments));
  };
  for (int i = 0; i < u_segments; ++i) {
    for (int j = 0; j < v_segments; ++j) {
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return m;
}

Mesh make_cylinder(double radius, double height, int segments) {
  if (segments < 3) throw Error(ErrorCode::invalid_argument, "cylinder needs >= 3 segments");
  Mesh m;
  const auto bottom = add_ring(m, radius, -height / 2, segments);
  const auto top = add_ring(m, radius, height / 2, segments);
  connect_rings(m, bottom, top, true);
  cap_ring(m, bottom, -height / 2, false);
  cap_ring(m, top, height / 2, true);
  return m;
}

Mesh make_cup(double radius, double height, double wall, int segments) {
  if (segments < 3 || !(wall > 0) || wall >= radius || wall >= height) {
    throw Error(ErrorCode::invalid_argument,
                "cup needs >= 3 segments and 0 < wall < radius, height");
  }
  Mesh m;
  const double inner = radius - wall;
  const auto outer_bottom = add_ring(m, radius, 0, segments);
  const auto outer_top = add_ring(m, radius, height, segments);
  const auto inner_top = add_ring(m, inner, height, segments);
  const auto inner_bottom = add_ring(m, inner, wall, segments);
  connect_rings(m, outer_bottom, outer_top, true);   // outside wall
  connect_rings(m, inner_top, outer_top, false);     // rim, facing up
  connect_rings(m, inner_bottom, inner_top, false);  // inside wall, facing the axis
  cap_ring(m, outer_bottom, 0, false);               // underside
  cap_ring(m, inner_bottom, wall, true);             // floor of the cavity
  return m;
}

void append_mesh(Mesh& a, const Mesh& b) {
  const auto offset = static_cast<std::uint32_t>(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto t : b.triangles) {
    for (auto& i : t) i += offset;
    a.triangles.push_back(t);
  }
}

void translate_mesh(Mesh& mesh, const Vec3& offset) {
  for (auto& v : mesh.vertices) v += offset;
}

}  // namespace vp
