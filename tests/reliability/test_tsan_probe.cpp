// The thread sanitizer build's configuration (tests/tsan_ignorelist.txt, tests/tsan.supp, TBB
// limited by serialize_tbb_under_thread_sanitizer): TBB's own hand-offs between threads are not
// reported, and a real race inside a parallel_for body still is. Runs tsan_probe with the
// suppressions `make tsan` uses.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace {

struct ProbeRun {
  int status = -1;
  std::string output;  // stdout and stderr
};

ProbeRun run_probe(const std::string& mode) {
  const std::string command = std::string("TSAN_OPTIONS=halt_on_error=1:suppressions=") +
                              VP_TSAN_SUPPRESSIONS + " " + VP_TSAN_PROBE + " " + mode + " 2>&1";
  ProbeRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  char buffer[4096];
  for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;)
    run.output.append(buffer, n);
  const int status = pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

TEST(ThreadSanitizerConfiguration, TbbHandOffsBetweenThreadsAreNotReported) {
  for (int attempt = 0; attempt < 5; ++attempt) {
    const ProbeRun run = run_probe("clean");
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_EQ(run.output.find("ThreadSanitizer"), std::string::npos) << run.output;
  }
}

TEST(ThreadSanitizerConfiguration, ARaceInsideAParallelForBodyIsReported) {
  const ProbeRun run = run_probe("race");
  EXPECT_EQ(run.status, 66) << run.output;  // TSan's exit code after a report
  // The first report (it halts there) is the deliberate one, on the shared variable, not one on
  // memory inside TBB.
  EXPECT_NE(run.output.find("Location is global '(anonymous namespace)::shared_total'"),
            std::string::npos)
      << run.output;
}

}  // namespace
