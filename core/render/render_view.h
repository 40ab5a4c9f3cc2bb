#pragma once
// A shaded picture of the mesh from a camera, ray traced with Embree, optionally coloured by a
// per-triangle or per-vertex field.
#include <span>

#include "mesh/mesh.h"
#include "render/color_map.h"
#include "render/image.h"
#include "visibility/camera.h"
#include "visibility/embree_scene.h"

namespace vp {

struct RenderOptions {
  std::span<const double> triangle_values;  ///< #F values, or empty
  std::span<const double>
      vertex_values;  ///< #V values (interpolated), or empty; wins over triangles
  ColorMap color_map = ColorMap::rainbow;
  bool normalize =
      true;  ///< rescale the field to [0,1] by its quantiles (else values are used as t)
  double quantile_tail = 0.01;  ///< with normalize: the field's 1% and 99% quantiles map to 0 and 1
  bool shade = true;            ///< multiply by a headlight Lambert term
  Rgb8 surface = {200, 200, 205};
  Rgb8 background = {255, 255, 255};
};

/// Renders `mesh` (whose Embree scene is `scene`) through `camera` at the camera's resolution.
Image render_view(const Mesh& mesh, const EmbreeScene& scene, const Camera& camera,
                  const RenderOptions& options = {});

}  // namespace vp
