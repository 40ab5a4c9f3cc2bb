#pragma once
// Append-only storage for sparse rows: large blocks, huge-page backed, that never move. A worker
// thread writes each row once, where it is computed; nothing copies it afterwards.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "common/huge_pages.h"

namespace vp {

/// One sparse row inside an arena: `size` (triangle, area) pairs, triangles ascending.
struct RowSlice {
  std::uint32_t* triangles = nullptr;
  float* areas = nullptr;
  std::size_t size = 0;
};

class RowArena {
 public:
  /// Room for `capacity` more entries, contiguous; valid until the next reserve.
  RowSlice reserve(std::size_t capacity);
  /// Seals the first `used` entries of the last reserved room as a row.
  RowSlice commit(std::size_t used);
  /// A copy of `triangles`/`areas` (`size` each) as a new row.
  RowSlice append(const std::uint32_t* triangles, const float* areas, std::size_t size);

 private:
  struct Block {
    std::unique_ptr<std::byte[], FreeDeleter> memory;
    std::size_t capacity = 0;  ///< entries
    std::size_t used = 0;
    std::uint32_t* triangles() const { return reinterpret_cast<std::uint32_t*>(memory.get()); }
    float* areas() const {
      return reinterpret_cast<float*>(memory.get() + capacity * sizeof(std::uint32_t));
    }
  };
  std::vector<Block> blocks_;
};

}  // namespace vp
