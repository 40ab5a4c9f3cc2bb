#include "similarity/sphere_interpolation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"

namespace vp {

namespace {

double triple(const Vec3& a, const Vec3& b, const Vec3& c) {
  return dot(a, cross(b, c));
}

// The cube face (0..5) a unit direction projects on, and its (u, v) in [-1, 1].
void cube_coordinates(const Vec3& d, int& face, double& u, double& v) {
  const double ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
  if (ax >= ay && ax >= az) {
    face = d.x > 0 ? 0 : 1;
    u = d.y / ax, v = d.z / ax;
  } else if (ay >= az) {
    face = d.y > 0 ? 2 : 3;
    u = d.x / ay, v = d.z / ay;
  } else {
    face = d.z > 0 ? 4 : 5;
    u = d.x / az, v = d.y / az;
  }
}

}  // namespace

SphereInterpolator::SphereInterpolator(const ViewpointSphere& sphere)
    : neighbours_(sphere.neighbours), faces_(sphere.faces), faces_of_vertex_(sphere.size()) {
  VP_CHECK(!sphere.positions.empty());
  directions_.reserve(sphere.size());
  for (const auto& p : sphere.positions) directions_.push_back(normalized(p));
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    for (auto v : faces_[f]) faces_of_vertex_[v].push_back(static_cast<std::uint32_t>(f));
  }
  // About four cells per viewpoint on each axis of a face keeps the greedy walk to a step or two.
  resolution_ =
      std::max(4, static_cast<int>(std::sqrt(static_cast<double>(sphere.size()) / 6.0) * 2));
  seed_of_cell_.resize(static_cast<std::size_t>(6 * resolution_ * resolution_));
  for (int face = 0; face < 6; ++face) {
    for (int i = 0; i < resolution_; ++i) {
      for (int j = 0; j < resolution_; ++j) {
        const double u = -1 + (i + 0.5) * 2.0 / resolution_;
        const double v = -1 + (j + 0.5) * 2.0 / resolution_;
        Vec3 d;
        const double sign = face % 2 == 0 ? 1.0 : -1.0;
        if (face < 2)
          d = {sign, u, v};
        else if (face < 4)
          d = {u, sign, v};
        else
          d = {u, v, sign};
        seed_of_cell_[cell_of(normalized(d))] = nearest_viewpoint(sphere, d);
      }
    }
  }
}

std::size_t SphereInterpolator::cell_of(const Vec3& unit) const {
  int face = 0;
  double u = 0, v = 0;
  cube_coordinates(unit, face, u, v);
  const int i = std::clamp(static_cast<int>((u + 1) * 0.5 * resolution_), 0, resolution_ - 1);
  const int j = std::clamp(static_cast<int>((v + 1) * 0.5 * resolution_), 0, resolution_ - 1);
  return static_cast<std::size_t>((face * resolution_ + i) * resolution_ + j);
}

std::uint32_t SphereInterpolator::nearest(const Vec3& direction) const {
  const Vec3 d = normalized(direction);
  std::uint32_t current = seed_of_cell_[cell_of(d)];
  double best = dot(directions_[current], d);
  for (bool moved = true; moved;) {
    moved = false;
    for (auto n : neighbours_[current]) {
      const double c = dot(directions_[n], d);
      if (c > best) best = c, current = n, moved = true;
    }
  }
  return current;
}

BarycentricSample SphereInterpolator::barycentric(const Vec3& direction) const {
  const Vec3 d = normalized(direction);
  const std::uint32_t near = nearest(d);
  // The containing face almost always touches the nearest viewpoint; its neighbours' faces cover
  // the rare exceptions.
  double best_min = -std::numeric_limits<double>::infinity();
  std::array<double, 3> best_weights{1, 0, 0};
  std::array<std::uint32_t, 3> best_face{near, near, near};
  auto consider = [&](std::uint32_t vertex) {
    for (auto f : faces_of_vertex_[vertex]) {
      const auto& [a, b, c] = faces_[f];
      const Vec3 &pa = directions_[a], &pb = directions_[b], &pc = directions_[c];
      std::array<double, 3> w{triple(d, pb, pc), triple(pa, d, pc), triple(pa, pb, d)};
      const double sum = w[0] + w[1] + w[2];
      if (!(sum > 0)) continue;
      for (auto& x : w) x /= sum;
      const double lowest = std::min({w[0], w[1], w[2]});
      if (lowest > best_min) best_min = lowest, best_weights = w, best_face = faces_[f];
    }
  };
  consider(near);
  if (best_min < -1e-12) {
    for (auto n : neighbours_[near]) consider(n);
  }
  BarycentricSample sample;
  double total = 0;
  for (auto& w : best_weights) total += (w = std::max(w, 0.0));
  for (int k = 0; k < 3; ++k) {
    sample.viewpoints[static_cast<std::size_t>(k)] = best_face[static_cast<std::size_t>(k)];
    sample.weights[static_cast<std::size_t>(k)] =
        static_cast<float>(best_weights[static_cast<std::size_t>(k)] / total);
  }
  return sample;
}

}  // namespace vp
