#include "visibility/projected_areas.h"

#include "common/error.h"

namespace vp {

ProjectedAreas::ProjectedAreas(std::size_t triangles, std::vector<RowSlice> rows,
                               std::vector<RowArena> storage)
    : triangle_count(triangles), rows_(std::move(rows)), storage_(std::move(storage)) {}

ProjectedAreas::ProjectedAreas(const ProjectedAreas& other)
    : triangle_count(other.triangle_count), view_solid_angle(other.view_solid_angle) {
  rows_.reserve(other.rows_.size());
  for (std::size_t v = 0; v < other.viewpoint_count(); ++v) {
    append_row(other.row_triangles(v), other.row_areas(v));
  }
}

ProjectedAreas& ProjectedAreas::operator=(const ProjectedAreas& other) {
  if (this != &other) *this = ProjectedAreas(other);
  return *this;
}

std::size_t ProjectedAreas::nonzero_count() const {
  std::size_t total = 0;
  for (const RowSlice& row : rows_) total += row.size;
  return total;
}

void ProjectedAreas::append_row(std::span<const std::uint32_t> triangles,
                                std::span<const float> areas) {
  VP_CHECK(triangles.size() == areas.size());
  for (std::size_t k = 0; k < triangles.size(); ++k) {
    VP_CHECK(triangles[k] < triangle_count && (k == 0 || triangles[k - 1] < triangles[k]));
  }
  if (storage_.empty()) storage_.emplace_back();
  rows_.push_back(storage_.back().append(triangles.data(), areas.data(), triangles.size()));
}

}  // namespace vp
