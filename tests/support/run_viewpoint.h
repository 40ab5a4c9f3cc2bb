#pragma once
// Runs a shell command, or the built `viewpoint` command line (build/bin/viewpoint), and captures
// its exit status and output.
#include <string>

namespace vp::test {

struct CommandResult {
  int status = -1;  ///< exit status, -1 if killed by a signal
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

/// Runs `command` with /bin/sh; `out` is what it writes to stdout (redirect stderr in the command
/// to have it there too, e.g. "... 2>&1"), `err` stays empty.
CommandResult run_shell(const std::string& command);

/// `arguments` is appended to the command line as is (quote paths with spaces yourself).
CommandResult run_viewpoint(const std::string& arguments);

}  // namespace vp::test
