#pragma once
// Projected areas a(o,v): the solid angle that the visible part of triangle o subtends at viewpoint
// v, stored sparsely (per viewpoint only the visible triangles), so memory grows with what is seen.
#include <cstdint>
#include <span>
#include <vector>

namespace vp {

/// Sparse #N x #F matrix in compressed rows: row v holds the visible triangles of viewpoint v.
struct ProjectedAreas {
  std::size_t triangle_count = 0;
  std::vector<std::uint64_t> row_offsets;  ///< #N+1 offsets into triangles/areas
  std::vector<std::uint32_t> triangles;    ///< triangle ids, ascending within a row
  std::vector<float> areas;                ///< solid angles (sr), > 0
  double view_solid_angle = 0;             ///< solid angle of one camera's whole image (sr), for HM

  std::size_t viewpoint_count() const { return row_offsets.empty() ? 0 : row_offsets.size() - 1; }
  std::span<const std::uint32_t> row_triangles(std::size_t v) const {
    return {triangles.data() + row_offsets[v], triangles.data() + row_offsets[v + 1]};
  }
  std::span<const float> row_areas(std::size_t v) const {
    return {areas.data() + row_offsets[v], areas.data() + row_offsets[v + 1]};
  }
};

/// Appends one row; triangle ids must be ascending.
void append_row(ProjectedAreas& matrix, std::span<const std::uint32_t> triangles,
                std::span<const float> areas);

}  // namespace vp
