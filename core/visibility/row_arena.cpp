#include "visibility/row_arena.h"

#include <algorithm>

#include "common/error.h"

namespace vp {

namespace {

// Blocks grow geometrically from 64 Ki entries (small test matrices stay small) to 4 Mi entries
// (32 MiB: a few dozen rows of a 1M-triangle mesh; pages never touched cost nothing).
constexpr std::size_t kFirstBlockEntries = std::size_t{1} << 16;
constexpr std::size_t kLargestBlockEntries = std::size_t{1} << 22;

}  // namespace

RowSlice RowArena::reserve(std::size_t capacity) {
  if (blocks_.empty() || blocks_.back().capacity - blocks_.back().used < capacity) {
    const std::size_t grown = blocks_.empty()
                                  ? kFirstBlockEntries
                                  : std::min(kLargestBlockEntries, 2 * blocks_.back().capacity);
    Block block;
    block.capacity = std::max(grown, capacity);
    block.memory =
        allocate_huge_page_buffer(block.capacity * (sizeof(std::uint32_t) + sizeof(float)));
    blocks_.push_back(std::move(block));
  }
  const Block& block = blocks_.back();
  return {block.triangles() + block.used, block.areas() + block.used, capacity};
}

RowSlice RowArena::commit(std::size_t used) {
  VP_CHECK(!blocks_.empty() && used <= blocks_.back().capacity - blocks_.back().used);
  Block& block = blocks_.back();
  const RowSlice slice{block.triangles() + block.used, block.areas() + block.used, used};
  block.used += used;
  return slice;
}

RowSlice RowArena::append(const std::uint32_t* triangles, const float* areas, std::size_t size) {
  const RowSlice room = reserve(size);
  std::copy_n(triangles, size, room.triangles);
  std::copy_n(areas, size, room.areas);
  return commit(size);
}

}  // namespace vp
