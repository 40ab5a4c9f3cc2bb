#pragma once
// ThreadSanitizer builds (VP_SANITIZE=thread) only: libtbb is not instrumented, so TSan cannot see
// the synchronisation by which TBB hands a task (and its stack, and the data it was given) from
// one thread to another, and reports every hand-off inside parallel_for as a race. Running TBB
// (and Embree's BVH builds, which use it) on the calling thread leaves only reports about the
// program's own threads: the server's I/O, handler and worker pools, the index and the store.
// What TBB still hands between those threads (the memory of a finished thread's tasks, reused by
// another's) is left to tests/tsan_ignorelist.txt and tests/tsan.supp.
namespace vp {

/// Call first in main(). Limits TBB to one thread under ThreadSanitizer; does nothing otherwise.
void serialize_tbb_under_thread_sanitizer();

}  // namespace vp
