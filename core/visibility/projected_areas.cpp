#include "visibility/projected_areas.h"

#include "common/error.h"

namespace vp {

void append_row(ProjectedAreas& matrix, std::span<const std::uint32_t> triangles,
                std::span<const float> areas) {
  VP_CHECK(triangles.size() == areas.size());
  if (matrix.row_offsets.empty()) matrix.row_offsets.push_back(0);
  matrix.triangles.insert(matrix.triangles.end(), triangles.begin(), triangles.end());
  matrix.areas.insert(matrix.areas.end(), areas.begin(), areas.end());
  matrix.row_offsets.push_back(matrix.triangles.size());
}

}  // namespace vp
