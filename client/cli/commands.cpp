#include "command.h"

namespace vp::cli {

extern const Command analyze_command;
extern const Command compare_command;
extern const Command map_command;
extern const Command eval_command;
extern const Command upload_command;
extern const Command query_command;
extern const Command report_command;

std::span<const Command> all_commands() {
  static const Command commands[] = {
      analyze_command,
      compare_command,
      map_command,
      eval_command,
      upload_command,
      query_command,
      report_command,
  };
  return commands;
}

}  // namespace vp::cli
