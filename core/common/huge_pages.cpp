#include "common/huge_pages.h"

#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <new>

namespace vp {

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

}  // namespace

void advise_huge_pages(void* data, std::size_t bytes) {
#ifdef MADV_HUGEPAGE
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t last = (begin + bytes) & ~(kHugePage - 1);
  // Advice only: where the kernel declines, the memory is simply backed by small pages.
  if (last > first) (void)::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

void FreeDeleter::operator()(void* p) const {
  std::free(p);
}

std::unique_ptr<std::byte[], FreeDeleter> allocate_huge_page_buffer(std::size_t bytes) {
  if (bytes < kHugePage) {  // below one huge page: an ordinary allocation
    void* small = std::malloc(bytes == 0 ? 1 : bytes);
    if (!small) throw std::bad_alloc();
    return std::unique_ptr<std::byte[], FreeDeleter>(static_cast<std::byte*>(small));
  }
  const std::size_t rounded = (bytes + kHugePage - 1) & ~(kHugePage - 1);
  void* p = std::aligned_alloc(kHugePage, rounded);
  if (!p) throw std::bad_alloc();
  advise_huge_pages(p, rounded);
  return std::unique_ptr<std::byte[], FreeDeleter>(static_cast<std::byte*>(p));
}

}  // namespace vp
