// Orthographic pictures of the viewpoint sphere coloured by a measure.
#include "render/sphere_map.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <tbb/parallel_for.h>

#include "common/error.h"
#include "render/color_map.h"
#include "visibility/camera.h"

namespace vp {

namespace {

/// A view of the unit sphere: image x along `right`, image y along `up`, the viewer on `toward`.
struct SphereView {
  Vec3 right, up, toward;
};

/// The value at unit direction d, interpolated in the icosphere face around the nearest viewpoint.
double interpolate(const ViewpointSphere& sphere,
                   const std::vector<std::vector<std::uint32_t>>& faces_of,
                   std::span<const double> t, const Vec3& d) {
  std::uint32_t nearest = 0;
  double best = -2;
  for (std::uint32_t v = 0; v < sphere.size(); ++v) {
    const double c = dot(sphere.positions[v], d);
    if (c > best) {
      best = c;
      nearest = v;
    }
  }
  for (const std::uint32_t f : faces_of[nearest]) {
    const auto& face = sphere.faces[f];
    const Vec3& a = sphere.positions[face[0]];
    const Vec3& b = sphere.positions[face[1]];
    const Vec3& c = sphere.positions[face[2]];
    // d = la a + lb b + lc c (Cramer); all weights >= 0 inside the face's cone.
    const double det = dot(a, cross(b, c));
    if (det == 0) continue;
    const double la = dot(d, cross(b, c)) / det;
    const double lb = dot(a, cross(d, c)) / det;
    const double lc = dot(a, cross(b, d)) / det;
    constexpr double slack = -1e-9;
    if (la < slack || lb < slack || lc < slack) continue;
    const double sum = la + lb + lc;
    return (la * t[face[0]] + lb * t[face[1]] + lc * t[face[2]]) / sum;
  }
  return t[nearest];
}

}  // namespace

Image render_sphere_map(const ViewpointSphere& sphere, std::span<const double> values,
                        MeasureSense sense, std::span<const std::uint32_t> marked, int size,
                        const Vec3& up) {
  VP_CHECK(values.size() == sphere.size() && size > 0);
  std::vector<double> t = normalize_range(values);
  if (sense == MeasureSense::lower_is_better) {
    for (double& x : t) x = 1 - x;  // red marks the best view whichever way the measure runs
  }
  std::vector<std::vector<std::uint32_t>> faces_of(sphere.size());
  for (std::uint32_t f = 0; f < sphere.faces.size(); ++f) {
    for (const std::uint32_t v : sphere.faces[f]) faces_of[v].push_back(f);
  }

  // With Z up: from -Y (x to the right) and from +Y; the same frame turned onto `up`.
  const Vec3 back = up_fallback(up);
  const Vec3 right = cross(back, up);
  const SphereView views[2] = {{right, up, -back}, {-right, up, back}};
  Image image(2 * size, size);
  const double radius = 0.47 * size;
  const double centre = 0.5 * size;
  for (int half = 0; half < 2; ++half) {
    const SphereView& view = views[half];
    tbb::parallel_for(0, size, [&](int row) {
      for (int column = 0; column < size; ++column) {
        const double x = (column + 0.5 - centre) / radius;
        const double y = (centre - row - 0.5) / radius;
        const double r2 = x * x + y * y;
        if (r2 > 1) continue;
        const double z = std::sqrt(1 - r2);
        const Vec3 d = x * view.right + y * view.up + z * view.toward;
        const Rgb8 base = map_color(ColorMap::rainbow, interpolate(sphere, faces_of, t, d));
        const double light = 0.45 + 0.55 * z;
        Rgb8 color;
        for (int c = 0; c < 3; ++c)
          color[c] = static_cast<std::uint8_t>(std::lround(base[c] * light));
        image.set(half * size + column, row, color);
      }
    });
    // Marked viewpoints: a black dot in a white ring, where the viewpoint faces this view.
    const double dot_radius = std::max(2.0, size / 45.0);
    for (const std::uint32_t m : marked) {
      VP_CHECK(m < sphere.size());
      const Vec3 p = normalized(sphere.positions[m]);
      if (dot(p, view.toward) < 0) continue;
      const double px = half * size + centre + radius * dot(p, view.right);
      const double py = centre - radius * dot(p, view.up);
      for (int row = static_cast<int>(py - dot_radius - 2); row <= py + dot_radius + 2; ++row) {
        for (int column = static_cast<int>(px - dot_radius - 2); column <= px + dot_radius + 2;
             ++column) {
          if (row < 0 || row >= size || column < half * size || column >= (half + 1) * size)
            continue;
          const double distance = std::hypot(column + 0.5 - px, row + 0.5 - py);
          if (distance <= dot_radius) {
            image.set(column, row, {0, 0, 0});
          } else if (distance <= dot_radius + 1.5) {
            image.set(column, row, {255, 255, 255});
          }
        }
      }
    }
  }
  return image;
}

}  // namespace vp
