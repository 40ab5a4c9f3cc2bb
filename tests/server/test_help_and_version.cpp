// Every `viewpoint` subcommand and viewpoint-server answer --help (usage on stdout, exit 0) and
// --version (exit 0), whatever else is on the command line; the settings both take print the same
// ranges and are refused with the same reason (one vocabulary, pipeline/settings_vocabulary.h).
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "server_process.h"
#include "support/run_viewpoint.h"

namespace vp::server::test {
namespace {

/// The subcommands `viewpoint --help` lists under "commands:".
std::vector<std::string> subcommands() {
  const auto help = vp::test::run_viewpoint("--help");
  EXPECT_EQ(help.status, 0);
  std::vector<std::string> names;
  std::istringstream lines(help.out.substr(help.out.find("commands:")));
  std::string line;
  std::getline(lines, line);
  while (std::getline(lines, line) && line.starts_with("  ")) {
    names.push_back(line.substr(2, line.find(':') - 2));
  }
  return names;
}

TEST(HelpAndVersion, EverySubcommandAnswersHelpAndVersion) {
  const auto names = subcommands();
  ASSERT_GE(names.size(), 13u);
  for (const std::string& name : names) {
    for (const std::string extra : {"", " some-file.obj --json", " --viewpoints 42"}) {
      const auto help = vp::test::run_viewpoint(name + extra + " --help");
      EXPECT_EQ(help.status, 0) << name << extra << ": " << help.err;
      EXPECT_TRUE(help.out.starts_with("usage: viewpoint " + name)) << name << ": " << help.out;
      EXPECT_EQ(help.err, "") << name;
    }
    const auto version = vp::test::run_viewpoint(name + " --version");
    EXPECT_EQ(version.status, 0) << name << ": " << version.err;
    EXPECT_TRUE(version.out.starts_with("viewpoint ")) << name << ": " << version.out;
  }
  const auto version = vp::test::run_viewpoint("--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_TRUE(version.out.starts_with("viewpoint 0.")) << version.out;
  // Anything else unknown stays a usage error.
  EXPECT_EQ(vp::test::run_viewpoint("eval --frobnicate").status, 2);
}

TEST(HelpAndVersion, TheServerAnswersHelpAndVersion) {
  const ServerExit help = run_server_to_exit({"--help"});
  EXPECT_EQ(help.status, 0) << help.err;
  EXPECT_TRUE(help.out.starts_with("usage: viewpoint-server")) << help.out;
  EXPECT_NE(help.out.find("--max-heavy-requests"), std::string::npos);
  const ServerExit version = run_server_to_exit({"--version"});
  EXPECT_EQ(version.status, 0) << version.err;
  EXPECT_TRUE(version.out.starts_with("viewpoint-server 0.")) << version.out;
}

/// The server's "analysis settings" section of --help: "--viewpoints N" -> what follows it.
std::map<std::string, std::string> server_settings_help() {
  const ServerExit help = run_server_to_exit({"--help"});
  EXPECT_EQ(help.status, 0) << help.err;
  std::map<std::string, std::string> settings;
  const auto start = help.out.find("analysis settings");
  EXPECT_NE(start, std::string::npos) << help.out;
  if (start == std::string::npos) return settings;
  std::istringstream lines(help.out.substr(start));
  std::string line, name;
  std::getline(lines, line);
  while (std::getline(lines, line)) {
    if (line.starts_with("      ")) {
      settings[name] = line.substr(6);
    } else if (line.starts_with("  --")) {
      name = line.substr(2, line.find(" [") - 2);  // without the environment variable
    }
  }
  return settings;
}

TEST(HelpAndVersion, TheCommandLineAndTheServerPrintTheSameRanges) {
  const auto server = server_settings_help();
  for (const char* name : {"--viewpoints N", "--resolution WxH", "--estimator image|object",
                           "--samples K", "--max-triangles N", "--bands L", "--weights NAME:W,...",
                           "--normalization NAME", "--rotation shared|each"}) {
    ASSERT_TRUE(server.count(name)) << name;
  }
  // analyze takes the channel's settings, compare those and the comparison's.
  const auto analyze = vp::test::run_viewpoint("analyze --help");
  const auto compare = vp::test::run_viewpoint("compare --help");
  ASSERT_EQ(analyze.status, 0);
  ASSERT_EQ(compare.status, 0);
  std::size_t in_analyze = 0;
  for (const auto& [name, text] : server) {
    const std::string line = "  " + name + ": " + text + "\n";
    EXPECT_NE(compare.out.find(line), std::string::npos) << line << compare.out;
    in_analyze += analyze.out.find(line) != std::string::npos;
  }
  EXPECT_EQ(in_analyze, 6u) << analyze.out;  // viewpoints .. max-triangles
  EXPECT_NE(analyze.out.find("12, 42, 162, 642 or 2562 (default 642)"), std::string::npos);
  EXPECT_NE(analyze.out.find("sides 8..8192 (default 640x480)"), std::string::npos);
}

TEST(HelpAndVersion, TheCommandLineAndTheServerRefuseTheSameValues) {
  const auto db = std::filesystem::temp_directory_path() /
                  ("viewpoint-refusals-" + std::to_string(::getpid()) + ".db");
  const std::vector<std::pair<std::string, std::string>> refused{
      {"--viewpoints", "10242"},    {"--viewpoints", "100"},   {"--viewpoints", "many"},
      {"--resolution", "9000x480"}, {"--resolution", "640"},   {"--resolution", "7x7"},
      {"--samples", "0"},           {"--estimator", "pixels"}, {"--input", "mass"},
      {"--max-triangles", "0"},     {"--bands", "17"},         {"--bands", "0"},
      {"--weights", "foo:1"},       {"--alpha", "2"},          {"--normalization", "z"},
      {"--rotation", "both"}};
  for (const auto& [flag, value] : refused) {
    const auto cli = vp::test::run_viewpoint("compare a.obj b.obj " + flag + " " + value);
    const ServerExit server = run_server_to_exit({flag, value, "--db", db.string()}, {}, 10);
    EXPECT_EQ(cli.status, 2) << flag << " " << value;
    EXPECT_EQ(server.status, 2) << flag << " " << value;
    const std::string cli_reason = cli.err.substr(0, cli.err.find('\n'));
    const std::string server_reason = server.err.substr(0, server.err.find('\n'));
    const std::string prefix = "viewpoint compare: ";
    ASSERT_TRUE(cli_reason.starts_with(prefix)) << cli.err;
    ASSERT_TRUE(server_reason.starts_with("viewpoint-server: ")) << server.err;
    const std::string reason = cli_reason.substr(prefix.size());
    EXPECT_EQ(server_reason, "viewpoint-server: " + reason);
    EXPECT_TRUE(reason.starts_with(flag)) << reason;  // names the option
  }
  EXPECT_FALSE(std::filesystem::exists(db));  // refused before anything is opened
}

}  // namespace
}  // namespace vp::server::test
