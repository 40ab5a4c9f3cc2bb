#pragma once
// Command-line arguments of one subcommand: positionals and --options. A command declares which
// options take a value and which are switches; anything else is a usage error (exit 2).
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace vp::cli {

/// Bad usage: main prints the message and the usage line and exits 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `--help` or `-h` among a command's arguments: main prints the command's usage and the ranges of
/// the shared settings among `options` (everything the command takes).
class HelpRequested : public std::exception {
 public:
  explicit HelpRequested(std::set<std::string> command_options)
      : options(std::move(command_options)) {}
  const char* what() const noexcept override { return "help requested"; }
  std::set<std::string> options;
};

class Arguments {
 public:
  /// Parses `args` (without the program and subcommand names). `--name=value` and `--name value`
  /// both work for value options; switches take no value. Throws HelpRequested when `--help` or
  /// `-h` is anywhere among them.
  Arguments(const std::vector<std::string>& args, const std::set<std::string>& value_options,
            const std::set<std::string>& switches);

  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& name) const;
  std::optional<std::string> value(const std::string& name) const;
  /// All values of a repeatable option, in order.
  std::vector<std::string> values(const std::string& name) const;
  std::string value_or(const std::string& name, const std::string& fallback) const;
  long integer_or(const std::string& name, long fallback, long min, long max) const;
  double number_or(const std::string& name, double fallback, double min, double max) const;
  /// Exactly n positionals, else UsageError.
  void expect_positional(std::size_t min, std::size_t max = static_cast<std::size_t>(-1)) const;

 private:
  std::vector<std::string> positional_;
  std::multimap<std::string, std::string> values_;
  std::set<std::string> switches_;
};

}  // namespace vp::cli
