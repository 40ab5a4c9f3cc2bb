#pragma once
// Small channels of procedural meshes, computed once per test binary.
#include "channel/channel_analysis.h"
#include "mesh/bounding_sphere.h"

namespace vp::test {

inline ChannelSettings small_settings(std::size_t viewpoints = 162, int width = 160,
                                      int height = 120) {
  ChannelSettings s;
  s.viewpoints = viewpoints;
  s.visibility.width = width;
  s.visibility.height = height;
  return s;
}

inline ChannelAnalysis channel_of(const Mesh& mesh,
                                  const ChannelSettings& settings = small_settings()) {
  return analyze_channel(normalize_to_unit_sphere(mesh), settings);
}

}  // namespace vp::test
