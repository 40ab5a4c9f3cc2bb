#include "arguments.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace vp::cli {

Arguments::Arguments(const std::vector<std::string>& args,
                     const std::set<std::string>& value_options,
                     const std::set<std::string>& switches) {
  for (const std::string& a : args) {
    if (a == "--help" || a == "-h") {
      std::set<std::string> options = value_options;
      options.insert(switches.begin(), switches.end());
      throw HelpRequested(std::move(options));
    }
  }
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() < 3 || a.rfind("--", 0) != 0) {
      positional_.push_back(a);
      continue;
    }
    std::string name = a.substr(2);
    std::optional<std::string> inline_value;
    if (auto eq = name.find('='); eq != std::string::npos) {
      inline_value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    if (switches.count(name)) {
      if (inline_value) throw UsageError("--" + name + " takes no value");
      switches_.insert(name);
    } else if (value_options.count(name)) {
      if (inline_value) {
        values_.emplace(name, *inline_value);
      } else {
        if (i + 1 >= args.size()) throw UsageError("--" + name + " needs a value");
        values_.emplace(name, args[++i]);
      }
    } else {
      throw UsageError("unknown option --" + name);
    }
  }
}

bool Arguments::has(const std::string& name) const {
  return switches_.count(name) > 0 || values_.count(name) > 0;
}

std::optional<std::string> Arguments::value(const std::string& name) const {
  auto range = values_.equal_range(name);
  if (range.first == range.second) return std::nullopt;
  return std::prev(range.second)->second;  // the last one given wins
}

std::vector<std::string> Arguments::values(const std::string& name) const {
  std::vector<std::string> out;
  auto range = values_.equal_range(name);
  for (auto it = range.first; it != range.second; ++it) out.push_back(it->second);
  return out;
}

std::string Arguments::value_or(const std::string& name, const std::string& fallback) const {
  return value(name).value_or(fallback);
}

long Arguments::integer_or(const std::string& name, long fallback, long min, long max) const {
  const auto text = value(name);
  if (!text) return fallback;
  char* end = nullptr;
  errno = 0;
  const long n = std::strtol(text->c_str(), &end, 10);
  if (errno != 0 || end == text->c_str() || *end != '\0' || n < min || n > max) {
    throw UsageError("--" + name + " must be an integer in [" + std::to_string(min) + ", " +
                     std::to_string(max) + "], got '" + *text + "'");
  }
  return n;
}

double Arguments::number_or(const std::string& name, double fallback, double min,
                            double max) const {
  const auto text = value(name);
  if (!text) return fallback;
  char* end = nullptr;
  const double x = std::strtod(text->c_str(), &end);
  if (end == text->c_str() || *end != '\0' || !std::isfinite(x) || x < min || x > max) {
    throw UsageError("--" + name + " must be a number in [" + std::to_string(min) + ", " +
                     std::to_string(max) + "], got '" + *text + "'");
  }
  return x;
}

void Arguments::expect_positional(std::size_t min, std::size_t max) const {
  if (positional_.size() < min) throw UsageError("missing argument");
  if (positional_.size() > max) throw UsageError("unexpected argument '" + positional_[max] + "'");
}

}  // namespace vp::cli
