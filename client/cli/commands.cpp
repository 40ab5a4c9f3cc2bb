#include "command.h"

namespace vp::cli {

extern const Command analyze_command;

std::span<const Command> all_commands() {
  static const Command commands[] = {
      analyze_command,
  };
  return commands;
}

}  // namespace vp::cli
