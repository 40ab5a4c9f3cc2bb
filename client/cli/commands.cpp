#include "command.h"

namespace vp::cli {

extern const Command analyze_command;
extern const Command compare_command;
extern const Command map_command;
extern const Command eval_command;

std::span<const Command> all_commands() {
  static const Command commands[] = {
      analyze_command,
      compare_command,
      map_command,
      eval_command,
  };
  return commands;
}

}  // namespace vp::cli
