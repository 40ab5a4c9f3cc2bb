#include "sphere/viewpoint_sphere.h"

#include <algorithm>
#include <limits>
#include <map>
#include <utility>

#include "common/error.h"

namespace vp {

namespace {

struct Icosphere {
  std::vector<Vec3> directions;  // unit
  std::vector<std::array<std::uint32_t, 3>> faces;
};

Icosphere make_icosahedron() {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  Icosphere ico;
  const Vec3 raw[12] = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                        {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (const auto& p : raw) ico.directions.push_back(normalized(p));
  ico.faces = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
               {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
               {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  return ico;
}

// One subdivision: each face into four; midpoints appended in the order edges are first met.
Icosphere subdivide(const Icosphere& in) {
  Icosphere out;
  out.directions = in.directions;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoint_of;
  auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
    const auto key = std::minmax(a, b);
    auto [it, inserted] = midpoint_of.try_emplace({key.first, key.second}, 0);
    if (inserted) {
      it->second = static_cast<std::uint32_t>(out.directions.size());
      out.directions.push_back(normalized(in.directions[a] + in.directions[b]));
    }
    return it->second;
  };
  for (const auto& f : in.faces) {
    const std::uint32_t ab = midpoint(f[0], f[1]);
    const std::uint32_t bc = midpoint(f[1], f[2]);
    const std::uint32_t ca = midpoint(f[2], f[0]);
    out.faces.push_back({f[0], ab, ca});
    out.faces.push_back({f[1], bc, ab});
    out.faces.push_back({f[2], ca, bc});
    out.faces.push_back({ab, bc, ca});
  }
  return out;
}

}  // namespace

std::size_t viewpoint_count_for_level(int level) {
  std::size_t n = 10;
  for (int i = 0; i < level; ++i) n *= 4;
  return n + 2;
}

int level_for_viewpoint_count(std::size_t count) {
  for (int level = 0; level <= 6; ++level) {
    if (viewpoint_count_for_level(level) == count) return level;
  }
  throw Error(ErrorCode::invalid_argument,
              "viewpoint count must be one of 12, 42, 162, 642, 2562, 10242, 40962; got " +
                  std::to_string(count));
}

ViewpointSphere make_viewpoint_sphere(int level, double radius) {
  if (level < 0 || level > 6) {
    throw Error(ErrorCode::invalid_argument, "viewpoint sphere level must be in [0, 6]");
  }
  if (!(radius > 0) || !std::isfinite(radius)) {
    throw Error(ErrorCode::invalid_argument, "viewpoint sphere radius must be positive");
  }
  Icosphere ico = make_icosahedron();
  for (int i = 0; i < level; ++i) ico = subdivide(ico);

  ViewpointSphere sphere;
  sphere.level = level;
  sphere.radius = radius;
  sphere.faces = ico.faces;
  sphere.positions.reserve(ico.directions.size());
  for (const auto& d : ico.directions) sphere.positions.push_back(d * radius);
  sphere.neighbours.assign(ico.directions.size(), {});
  for (const auto& f : ico.faces) {
    for (int k = 0; k < 3; ++k) {
      sphere.neighbours[f[k]].push_back(f[(k + 1) % 3]);
      sphere.neighbours[f[k]].push_back(f[(k + 2) % 3]);
    }
  }
  for (auto& n : sphere.neighbours) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  return sphere;
}

std::uint32_t nearest_viewpoint(const ViewpointSphere& sphere, const Vec3& direction) {
  const Vec3 d = normalized(direction);
  std::uint32_t best = 0;
  double best_dot = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < sphere.positions.size(); ++i) {
    const double c = dot(sphere.positions[i], d);
    if (c > best_dot) {
      best_dot = c;
      best = static_cast<std::uint32_t>(i);
    }
  }
  return best;
}

}  // namespace vp
