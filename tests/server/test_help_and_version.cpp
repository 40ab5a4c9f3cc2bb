// Every `viewpoint` subcommand and viewpoint-server answer --help (usage on stdout, exit 0) and
// --version (exit 0), whatever else is on the command line.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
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

}  // namespace
}  // namespace vp::server::test
