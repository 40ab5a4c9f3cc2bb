#include "support/run_viewpoint.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "support/test_paths.h"

namespace vp::test {

CommandResult run_shell(const std::string& command) {
  CommandResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  while (std::size_t n = fread(buffer.data(), 1, buffer.size(), pipe))
    r.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

CommandResult run_viewpoint(const std::string& arguments) {
  const auto dir = temporary_directory("cli");
  CommandResult r = run_shell((binary_dir() / "bin" / "viewpoint").string() + " " + arguments +
                              " 2>" + (dir / "stderr").string());
  std::ifstream err(dir / "stderr");
  r.err.assign(std::istreambuf_iterator<char>(err), {});
  return r;
}

}  // namespace vp::test
