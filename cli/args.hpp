// A small declarative command-line parser: each subcommand lists its options once, and the same list
// drives parsing, validation and `--help`.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace quadsteer::cli {

/// Wrong command-line usage: reported as "error: …" with exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct OptionSpec {
  std::string name;        ///< without the leading "--"
  std::string value_name;  ///< empty for a flag
  std::string help;
};

struct CommandSpec {
  std::string name;
  std::string usage;    ///< e.g. "quadsteer check SCENARIO.json"
  std::string summary;  ///< one paragraph
  std::vector<OptionSpec> options;
  int min_positional = 0;
  int max_positional = 0;  ///< −1: unlimited
};

class Args {
 public:
  std::vector<std::string> positional;

  bool flag(const std::string& name) const { return flags_.count(name) > 0; }
  std::optional<std::string> value(const std::string& name) const;
  /// The option parsed as a number; UsageError naming the option when it is not one.
  std::optional<double> number(const std::string& name) const;
  std::optional<int> integer(const std::string& name) const;

  /// Parses argv[first..argc) against `spec`; throws UsageError. `--help` sets flag "help".
  static Args parse(const CommandSpec& spec, int argc, char** argv, int first);

 private:
  std::map<std::string, std::string> values_;
  std::map<std::string, bool> flags_;
};

std::string help_text(const CommandSpec& spec);

}  // namespace quadsteer::cli
