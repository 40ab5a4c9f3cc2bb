#pragma once
// Small channels of procedural meshes, computed once per test binary.
#include <cmath>
#include <vector>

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

/// ||a - b|| / ||a|| of two spheres of values.
inline double relative_l2(const std::vector<double>& a, const std::vector<double>& b) {
  double diff = 0, base = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    diff += (a[i] - b[i]) * (a[i] - b[i]);
    base += a[i] * a[i];
  }
  return std::sqrt(diff / base);
}

}  // namespace vp::test
