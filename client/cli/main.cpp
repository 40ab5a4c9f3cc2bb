// `viewpoint`: the offline command line. Exit 0 on success, 2 on bad usage, 1 on bad input, with a
// one-line reason on stderr. `viewpoint --help`, `viewpoint COMMAND --help` (usage on stdout) and
// `--version` exit 0.
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "arguments.h"
#include "channel_options.h"
#include "command.h"
#include "common/error.h"
#include "common/thread_sanitizer.h"

namespace {

void print_help(std::ostream& out) {
  out << "viewpoint: information-theoretic viewpoint analysis and shape retrieval\n\nusage:\n";
  for (const auto& c : vp::cli::all_commands()) out << "  viewpoint " << c.usage << "\n";
  out << "\ncommands:\n";
  for (const auto& c : vp::cli::all_commands()) out << "  " << c.name << ": " << c.summary << "\n";
  out << "\nviewpoint COMMAND --help prints a command's usage; viewpoint --version the version.\n";
}

// The command's usage, and the ranges of the shared settings it takes, from the settings
// vocabulary the server prints too: every command parses its arguments first, and the parse
// answers `--help` with the command's options (HelpRequested) before any work.
void print_command_help(const vp::cli::Command& command) {
  std::string settings;
  try {
    command.run({"--help"});
  } catch (const vp::cli::HelpRequested& help) {
    settings = vp::cli::settings_help(help.options);
  } catch (const std::exception&) {  // the usage alone
  }
  std::cout << "usage: viewpoint " << command.usage << "\n\n" << command.summary << "\n";
  if (!settings.empty()) std::cout << "\nsettings:\n" << settings;
  std::cout << "\nExit status: 0 success, 2 bad usage, 1 bad input.\n";
}

void print_version() {
  std::cout << "viewpoint " << VP_VERSION << "\n";
}

bool is_help(const std::string& arg) {
  return arg == "--help" || arg == "-h";
}

}  // namespace

int main(int argc, char** argv) {
  vp::serialize_tbb_under_thread_sanitizer();
  if (argc < 2 || is_help(argv[1])) {
    print_help(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? 2 : 0;
  }
  if (std::strcmp(argv[1], "--version") == 0) {
    print_version();
    return 0;
  }
  const std::string name = argv[1];
  for (const auto& command : vp::cli::all_commands()) {
    if (name != command.name) continue;
    const std::vector<std::string> args(argv + 2, argv + argc);
    // Asking for help or the version wins over anything else on the line.
    for (const std::string& arg : args) {
      if (is_help(arg)) {
        print_command_help(command);
        return 0;
      }
      if (arg == "--version") {
        print_version();
        return 0;
      }
    }
    try {
      return command.run(args);
    } catch (const vp::cli::UsageError& e) {
      std::cerr << "viewpoint " << name << ": " << e.what() << "\nusage: viewpoint "
                << command.usage << "\n";
      return 2;
    } catch (const vp::Error& e) {
      std::cerr << "viewpoint " << name << ": " << e.what() << "\n";
      return e.code() == vp::ErrorCode::invalid_argument ? 2 : 1;
    } catch (const std::exception& e) {
      std::cerr << "viewpoint " << name << ": " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "viewpoint: unknown command '" << name << "' (see viewpoint --help)\n";
  return 2;
}
