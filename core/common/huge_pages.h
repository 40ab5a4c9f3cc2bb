#pragma once
// Large buffers backed by transparent huge pages where the kernel offers them. On the virtual
// machines we run on, a first touch of a 4 KiB page costs about 11 us (a 560 MB array: 1.6 s of
// page faults); with 2 MiB pages the same array faults in 0.04-0.9 s.
#include <cstddef>
#include <memory>

namespace vp {

struct FreeDeleter {
  void operator()(void* p) const;
};

/// `bytes` of uninitialized memory; from 2 MiB up, 2 MiB-aligned and advised for huge pages.
std::unique_ptr<std::byte[], FreeDeleter> allocate_huge_page_buffer(std::size_t bytes);

}  // namespace vp
