// A program for test_tsan_probe (thread sanitizer build only): TBB used the way the server uses it
// (limited by serialize_tbb_under_thread_sanitizer, run from several threads, threads that ran a
// parallel_for exiting while others start one), with or without a deliberate data race inside the
// parallel_for bodies. `tsan_probe clean` must exit 0 with no report; `tsan_probe race` must be
// reported on shared_total.
#include <tbb/parallel_for.h>

#include <cstdio>
#include <string_view>
#include <thread>
#include <vector>

#include "common/thread_sanitizer.h"

namespace {

long shared_total = 0;  // written by every thread's bodies in the racing mode only

/// One thread's work: a parallel_for over its own vector (and, racing, over shared_total).
void work(bool race, std::vector<long>& own) {
  tbb::parallel_for(std::size_t{0}, own.size(), [&](std::size_t i) {
    own[i] = static_cast<long>(i) * 3;
    if (race) shared_total += static_cast<long>(i);  // the deliberate race
  });
}

}  // namespace

int main(int argc, char** argv) {
  vp::serialize_tbb_under_thread_sanitizer();
  const bool race = argc > 1 && std::string_view(argv[1]) == "race";
  for (int round = 0; round < 20; ++round) {
    std::vector<long> first(4096), second(4096), third(4096);
    // A thread runs its parallel_for and exits; then two run at once (the second reusing what TBB
    // kept of the first), like HTTP threads exiting at shutdown while a worker still builds a
    // scene.
    std::thread(work, race, std::ref(first)).join();
    std::thread a(work, race, std::ref(second));
    std::thread b(work, race, std::ref(third));
    a.join();
    b.join();
    for (std::size_t i = 0; i < first.size(); ++i) {
      if (first[i] != second[i] || second[i] != third[i]) return 2;
    }
  }
  std::printf("%ld\n", shared_total);
  return 0;
}
