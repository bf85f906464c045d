#include "commands.hpp"

#include <iostream>

namespace quadsteer::cli {

const std::vector<Command>& all_commands() {
  static const std::vector<Command> commands{check_command(), curve_command(), plan_command(), bench_command(), sweep_command(),
                                                import_command(), bench_external_command()};
  return commands;
}

io::ScenarioLoad load_scenario_reporting_warnings(const std::string& path) {
  io::ScenarioLoad load = io::load_scenario_file(path);
  for (const InputIssue& w : load.warnings) std::cerr << "warning: " << w.to_string() << "\n";
  return load;
}

}  // namespace quadsteer::cli
