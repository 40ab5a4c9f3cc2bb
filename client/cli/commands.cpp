#include "command.h"

namespace vp::cli {

extern const Command analyze_command;
extern const Command best_views_command;
extern const Command tour_command;
extern const Command saliency_command;
extern const Command ao_command;
extern const Command render_command;
extern const Command sphere_command;
extern const Command compare_command;
extern const Command map_command;
extern const Command eval_command;
extern const Command upload_command;
extern const Command query_command;
extern const Command report_command;

std::span<const Command> all_commands() {
  static const Command commands[] = {
      analyze_command, best_views_command, tour_command,    saliency_command, ao_command,
      render_command,  sphere_command,     compare_command, map_command,      eval_command,
      upload_command,  query_command,      report_command,
  };
  return commands;
}

}  // namespace vp::cli
