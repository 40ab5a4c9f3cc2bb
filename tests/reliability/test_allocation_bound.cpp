// A header that announces billions of elements is refused before anything is allocated for them:
// this binary replaces operator new to record the largest single request while each hostile file
// loads, and that stays far below what the headers announce.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "common/error.h"
#include "mesh/load_mesh.h"
#include "reliability/bad_corpus.h"

namespace {

std::atomic<std::size_t> largest_request{0};

void* counted_allocation(std::size_t size) {
  std::size_t seen = largest_request.load(std::memory_order_relaxed);
  while (size > seen && !largest_request.compare_exchange_weak(seen, size)) {
  }
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t size) {
  return counted_allocation(size);
}
void* operator new[](std::size_t size) {
  return counted_allocation(size);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}

namespace vp {
namespace {

std::span<const std::byte> as_bytes(const std::string& s) {
  return {reinterpret_cast<const std::byte*>(s.data()), s.size()};
}

// Largest single allocation while loading `bytes` (which must fail).
std::size_t largest_allocation_loading(const std::string& bytes, const std::string& hint) {
  largest_request = 0;
  try {
    load_mesh_memory(as_bytes(bytes), hint);
    ADD_FAILURE() << "accepted";
  } catch (const Error&) {
  }
  return largest_request.load();
}

TEST(AllocationBound, HostileFilesAllocateLittle) {
  // A corpus file is at most a few KiB; headers announce gigabytes. 64 MiB leaves room for the
  // OBJ reader's fixed 16 MiB read buffer, and nothing for believing a header.
  constexpr std::size_t kBound = 64u << 20;
  for (const auto& e : test::read_bad_corpus()) {
    const std::string bytes = test::read_bytes(e.file);
    std::string hint = e.file.extension().string();
    if (!hint.empty()) hint.erase(0, 1);
    EXPECT_LT(largest_allocation_loading(bytes, hint), kBound) << e.shown_name;
  }
}

TEST(AllocationBound, AnnouncedCountsJustUnderTheTriangleLimit) {
  // Counts under the 5M-triangle limit but with no body: refused by size, not after reserving
  // (reserving 5M vertices would take 120 MB).
  constexpr std::size_t kBound = 64u << 20;
  const std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4999999\nproperty double x\n"
      "property double y\nproperty double z\nelement face 4999999\n"
      "property list uchar int vertex_indices\nend_header\n";
  EXPECT_LT(largest_allocation_loading(ply, "ply"), kBound);
  EXPECT_LT(largest_allocation_loading("OFF\n4999999 4999999 0\n0 0 0\n", "off"), kBound);
  // Counts glued to the keyword, and a second vertex element the header check does not see.
  EXPECT_LT(largest_allocation_loading("OFF4000000000 1 0\n0 0 0\n", "off"), kBound);
  const std::string two_vertex_elements =
      "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\n"
      "property float z\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n0 0 0\n";
  EXPECT_LT(largest_allocation_loading(two_vertex_elements, "ply"), kBound);
}

}  // namespace
}  // namespace vp
