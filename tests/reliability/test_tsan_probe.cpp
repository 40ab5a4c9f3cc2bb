// The thread sanitizer build's configuration (tests/tsan_ignorelist.txt, tests/tsan.supp, TBB
// limited by serialize_tbb_under_thread_sanitizer): TBB's own hand-offs between threads are not
// reported, and a real race inside a parallel_for body still is. Runs tsan_probe with the
// suppressions `make tsan` uses.
#include <gtest/gtest.h>

#include <string>

#include "support/run_viewpoint.h"

namespace {

// The probe's exit status and everything it wrote (stdout and stderr).
vp::test::CommandResult run_probe(const std::string& mode) {
  return vp::test::run_shell(std::string("TSAN_OPTIONS=halt_on_error=1:suppressions=") +
                             VP_TSAN_SUPPRESSIONS + " " + VP_TSAN_PROBE + " " + mode + " 2>&1");
}

TEST(ThreadSanitizerConfiguration, TbbHandOffsBetweenThreadsAreNotReported) {
  for (int attempt = 0; attempt < 5; ++attempt) {
    const vp::test::CommandResult run = run_probe("clean");
    ASSERT_EQ(run.status, 0) << run.out;
    EXPECT_EQ(run.out.find("ThreadSanitizer"), std::string::npos) << run.out;
  }
}

TEST(ThreadSanitizerConfiguration, ARaceInsideAParallelForBodyIsReported) {
  const vp::test::CommandResult run = run_probe("race");
  EXPECT_EQ(run.status, 66) << run.out;  // TSan's exit code after a report
  // The first report (it halts there) is the deliberate one, on the shared variable, not one on
  // memory inside TBB.
  EXPECT_NE(run.out.find("Location is global '(anonymous namespace)::shared_total'"),
            std::string::npos)
      << run.out;
}

}  // namespace
