#pragma once
// Hand-made projected-area matrices for testing the channel math without rendering: every row sees
// a random subset of the triangles with random solid angles.
#include <cstdint>
#include <random>
#include <vector>

#include "visibility/projected_areas.h"

namespace vp::test {

/// A #viewpoints x #triangles sparse matrix; each entry is present with probability `density`
/// (at least one per row), with areas in (0.001, 0.1] sr. Deterministic for a seed.
inline ProjectedAreas random_projected_areas(std::size_t viewpoints, std::size_t triangles,
                                             double density, std::uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  ProjectedAreas areas;
  areas.triangle_count = triangles;
  areas.view_solid_angle = 1.0;
  std::vector<std::uint32_t> row_triangles;
  std::vector<float> row_areas;
  for (std::size_t v = 0; v < viewpoints; ++v) {
    row_triangles.clear();
    row_areas.clear();
    const std::size_t forced =
        static_cast<std::size_t>(unit(random) * static_cast<double>(triangles));
    for (std::size_t o = 0; o < triangles; ++o) {
      if (o != forced && unit(random) >= density) continue;
      row_triangles.push_back(static_cast<std::uint32_t>(o));
      row_areas.push_back(static_cast<float>(0.001 + 0.099 * unit(random)));
    }
    areas.append_row(row_triangles, row_areas);
  }
  return areas;
}

}  // namespace vp::test
