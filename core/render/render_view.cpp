// Primary rays through every pixel; flat headlight shading, field colours from the colour map.
#include "render/render_view.h"

#include <cmath>
#include <vector>

#include <tbb/parallel_for.h>

#include "common/error.h"
#include "visibility/closest_hit.h"

namespace vp {

Image render_view(const Mesh& mesh, const EmbreeScene& scene, const Camera& camera,
                  const RenderOptions& options) {
  VP_CHECK(options.triangle_values.empty() ||
           options.triangle_values.size() == mesh.triangles.size());
  VP_CHECK(options.vertex_values.empty() || options.vertex_values.size() == mesh.vertices.size());
  const bool per_vertex = !options.vertex_values.empty();
  const std::span<const double> field =
      per_vertex ? options.vertex_values : options.triangle_values;
  const std::vector<double> t = options.normalize
                                    ? normalize_quantiles(field, options.quantile_tail)
                                    : std::vector<double>(field.begin(), field.end());

  Image image(camera.width, camera.height, options.background);
  tbb::parallel_for(0, camera.height, [&](int row) {
    for (int column = 0; column < camera.width; ++column) {
      const Vec3 direction = normalized(pixel_direction(camera, column, row));
      const SurfaceHit hit = closest_hit(scene, camera.eye, direction);
      if (!hit.hit()) continue;
      Rgb8 base = options.surface;
      if (per_vertex) {
        const Triangle& tri = mesh.triangles[hit.triangle];
        const double value =
            (1 - hit.u - hit.v) * t[tri[0]] + hit.u * t[tri[1]] + hit.v * t[tri[2]];
        base = map_color(options.color_map, value);
      } else if (!t.empty()) {
        base = map_color(options.color_map, t[hit.triangle]);
      }
      // Two-sided headlight: open meshes show their inside too.
      const double lambert = std::abs(dot(triangle_normal(mesh, hit.triangle), direction));
      const double light = options.shade ? 0.25 + 0.75 * lambert : 1.0;
      Rgb8 color;
      for (int c = 0; c < 3; ++c)
        color[c] = static_cast<std::uint8_t>(std::lround(base[c] * light));
      image.set(column, row, color);
    }
  });
  return image;
}

}  // namespace vp
