#pragma once
// The channel of a procedural mesh at small test settings (162 viewpoints, 160x120 images), so the
// tests that need real visibility stay fast.
#include "channel/channel_analysis.h"
#include "mesh/bounding_sphere.h"
#include "mesh/procedural.h"

namespace vp::test {

/// An asymmetric test shape: a box with a torus beside it and a cylinder on top.
inline Mesh make_test_shape() {
  Mesh mesh = make_box(0.6, 0.4, 0.3, 2);
  Mesh torus = make_torus(0.5, 0.15, 24, 12);
  translate_mesh(torus, {1.0, 0.2, 0.0});
  append_mesh(mesh, torus);
  Mesh cylinder = make_cylinder(0.15, 0.6, 16);
  translate_mesh(cylinder, {-0.3, 0.0, 0.3});
  append_mesh(mesh, cylinder);
  return normalize_to_unit_sphere(mesh);
}

inline ChannelSettings small_settings(std::size_t viewpoints = 162) {
  ChannelSettings settings;
  settings.viewpoints = viewpoints;
  settings.visibility.width = 160;
  settings.visibility.height = 120;
  return settings;
}

inline ChannelAnalysis small_analysis(const Mesh& normalized, std::size_t viewpoints = 162) {
  return analyze_channel(normalized, small_settings(viewpoints));
}

}  // namespace vp::test
