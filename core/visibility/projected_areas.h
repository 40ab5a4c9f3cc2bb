#pragma once
// Projected areas a(o,v): the solid angle that the visible part of triangle o subtends at viewpoint
// v, stored sparsely (per viewpoint only the visible triangles), so memory grows with what is seen.
#include <cstdint>
#include <span>
#include <vector>

#include "visibility/row_arena.h"

namespace vp {

/// Sparse #N x #F matrix by rows: row v holds the visible triangles of viewpoint v (ascending) and
/// their values. Rows live in arena blocks owned by the matrix, each written once where it was
/// computed (laying them out again in one array cost a second pass over all of them and, on
/// fresh memory, page faults worth ~20% of the channel's time at 1M triangles).
class ProjectedAreas {
 public:
  std::size_t triangle_count = 0;
  double view_solid_angle = 0;  ///< solid angle of one camera's whole image (sr), for HM

  ProjectedAreas() = default;
  /// Takes the rows (one per viewpoint) and the arenas that hold them.
  ProjectedAreas(std::size_t triangles, std::vector<RowSlice> rows, std::vector<RowArena> storage);
  ProjectedAreas(const ProjectedAreas& other);  ///< deep copy, rows packed into one arena
  ProjectedAreas& operator=(const ProjectedAreas& other);
  ProjectedAreas(ProjectedAreas&&) noexcept = default;
  ProjectedAreas& operator=(ProjectedAreas&&) noexcept = default;

  std::size_t viewpoint_count() const { return rows_.size(); }
  std::size_t row_size(std::size_t v) const { return rows_[v].size; }
  /// Entries over all rows.
  std::size_t nonzero_count() const;
  std::span<const std::uint32_t> row_triangles(std::size_t v) const {
    return {rows_[v].triangles, rows_[v].size};
  }
  std::span<const float> row_areas(std::size_t v) const { return {rows_[v].areas, rows_[v].size}; }
  /// The row's values, writable (the channel normalizes them to p(o|v) in place).
  std::span<float> mutable_row_areas(std::size_t v) { return {rows_[v].areas, rows_[v].size}; }

  /// Appends one row (copied); triangle ids must be ascending and below triangle_count.
  void append_row(std::span<const std::uint32_t> triangles, std::span<const float> areas);

 private:
  std::vector<RowSlice> rows_;
  std::vector<RowArena> storage_;
};

}  // namespace vp
