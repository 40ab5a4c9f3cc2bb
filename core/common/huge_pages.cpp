#include "common/huge_pages.h"

#include <sys/mman.h>

#include <cstdlib>
#include <new>

namespace vp {

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

// Asks the kernel to back [data, data + bytes) (huge-page aligned) with huge pages. Advice only:
// where the kernel declines or lacks it, the memory is simply backed by small pages.
void advise_huge_pages([[maybe_unused]] void* data, [[maybe_unused]] std::size_t bytes) {
#ifdef MADV_HUGEPAGE
  (void)::madvise(data, bytes, MADV_HUGEPAGE);
#endif
}

}  // namespace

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
