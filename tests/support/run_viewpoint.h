#pragma once
// Runs the built `viewpoint` command line (build/bin/viewpoint) and captures its exit status and
// output.
#include <string>

namespace vp::test {

struct CommandResult {
  int status = -1;  ///< exit status, -1 if killed by a signal
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

/// `arguments` is appended to the command line as is (quote paths with spaces yourself).
CommandResult run_viewpoint(const std::string& arguments);

}  // namespace vp::test
