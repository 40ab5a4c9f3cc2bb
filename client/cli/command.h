#pragma once
// A subcommand of `viewpoint`: a name, a usage line and a function from arguments to an exit
// status. Each lives in its own file cmd_<name>.cpp and is listed once in commands.cpp.
#include <span>
#include <string>
#include <vector>

namespace vp::cli {

struct Command {
  const char* name;
  const char* usage;    ///< e.g. "analyze MESH [--viewpoints 642] ... [--json]"
  const char* summary;  ///< one line for `viewpoint --help`
  int (*run)(const std::vector<std::string>& args);
};

/// Every subcommand, in the order `--help` lists them.
std::span<const Command> all_commands();

}  // namespace vp::cli
