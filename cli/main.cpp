// quadsteer: command-line front end of the multi-modal Hybrid A* planner.
#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "quadsteer/io/errors.hpp"
#include "quadsteer/io/json_input.hpp"
#include "quadsteer/version.hpp"

using namespace quadsteer;
using namespace quadsteer::cli;

namespace {

std::string first_sentence(std::string text) {
  for (char& ch : text)
    if (ch == '\n') ch = ' ';
  const std::size_t end = text.find(". ");
  return end == std::string::npos ? text : text.substr(0, end + 1);
}

void print_overview(std::ostream& out) {
  out << "quadsteer " << QUADSTEER_VERSION_STRING
      << " — multi-modal Hybrid A* for four-wheel independent steering robots\n\n"
         "usage: quadsteer SUBCOMMAND [options]\n\nsubcommands:\n";
  std::size_t width = 0;  // the longest name and two spaces: "bench-external" must not run into its summary
  for (const Command& c : all_commands()) width = std::max(width, c.spec.name.size() + 4);
  for (const Command& c : all_commands()) {
    std::string name = "  " + c.spec.name;
    name.resize(width, ' ');
    out << name << first_sentence(c.spec.summary) << "\n";
  }
  out << "\n`quadsteer SUBCOMMAND --help` (or `quadsteer help SUBCOMMAND`) describes every option.\n"
         "exit codes: 0 success, 1 internal error, 2 bad input, 3 valid problem without a solution\n";
}

/// "error: unknown subcommand 'plna'; did you mean \"plan\"?" and the overview, on stderr.
int unknown_subcommand(const std::string& name) {
  std::vector<std::string> names;
  for (const Command& c : all_commands()) names.push_back(c.spec.name);
  std::string hint = io::json_input::unknown_key_hint(name, names);
  for (const std::string& known : names) {  // two letters swapped ("plna") is one slip, not two edits
    std::string a = name, b = known;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    if (hint.empty() && a == b) hint = "; did you mean \"" + known + "\"?";
  }
  std::cerr << "error: unknown subcommand '" << name << "'" << hint << "\n\n";
  print_overview(std::cerr);
  return kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_overview(std::cerr);
    return kExitBadInput;
  }
  const std::string sub = argv[1];
  if (sub == "--help" || sub == "-h" || sub == "help") {
    // `quadsteer help plan` is `quadsteer plan --help`.
    if (sub == "help" && argc > 2) {
      for (const Command& c : all_commands())
        if (c.spec.name == argv[2]) {
          std::cout << help_text(c.spec);
          return kExitOk;
        }
      return unknown_subcommand(argv[2]);
    }
    print_overview(std::cout);
    return kExitOk;
  }
  if (sub == "--version") {
    std::cout << "quadsteer " << QUADSTEER_VERSION_STRING << "\n";
    return kExitOk;
  }
  for (const Command& c : all_commands()) {
    if (c.spec.name != sub) continue;
    try {
      const Args args = Args::parse(c.spec, argc, argv, 2);
      if (args.flag("help")) {
        std::cout << help_text(c.spec);
        return kExitOk;
      }
      return c.run(args);
    } catch (const UsageError& e) {
      std::cerr << "error: " << e.what() << "\n(see `quadsteer " << sub << " --help`)\n";
      return kExitBadInput;
    } catch (const InputError& e) {
      for (const InputIssue& issue : e.issues()) std::cerr << "error: " << issue.to_string() << "\n";
      return kExitBadInput;
    } catch (const std::exception& e) {
      std::cerr << "internal error: " << e.what() << "\n";
      return kExitInternal;
    }
  }
  return unknown_subcommand(sub);
}
