// `viewpoint`: the offline command line. Exit 0 on success, 2 on bad usage, 1 on bad input, with a
// one-line reason on stderr.
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "arguments.h"
#include "command.h"
#include "common/error.h"
#include "common/thread_sanitizer.h"

namespace {

void print_help(std::ostream& out) {
  out << "viewpoint: information-theoretic viewpoint analysis and shape retrieval\n\nusage:\n";
  for (const auto& c : vp::cli::all_commands()) out << "  viewpoint " << c.usage << "\n";
  out << "\ncommands:\n";
  for (const auto& c : vp::cli::all_commands()) out << "  " << c.name << ": " << c.summary << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  vp::serialize_tbb_under_thread_sanitizer();
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    print_help(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? 2 : 0;
  }
  const std::string name = argv[1];
  for (const auto& command : vp::cli::all_commands()) {
    if (name != command.name) continue;
    const std::vector<std::string> args(argv + 2, argv + argc);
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
