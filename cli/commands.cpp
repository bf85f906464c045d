#include "commands.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>

namespace quadsteer::cli {

const std::vector<Command>& all_commands() {
  static const std::vector<Command> commands{check_command(),  curve_command(),  plan_command(),
                                                track_command(),  bench_command(),  sweep_command(),
                                                import_command(), bench_external_command()};
  return commands;
}

io::ScenarioLoad load_scenario_reporting_warnings(const std::string& path) {
  io::ScenarioLoad load = io::load_scenario_file(path);
  for (const InputIssue& w : load.warnings) std::cerr << "warning: " << w.to_string() << "\n";
  return load;
}

void write_file(const std::string& option, const std::string& path, const std::string& content) {
  std::ofstream file(path, std::ios::binary);
  if (!file || !(file << content) || !(file.flush()))
    throw UsageError("--" + option + ": cannot write '" + path + "'");
}

void check_output_path(const std::string& option, const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path folder = fs::path(path).parent_path();
  if (path.empty() || fs::is_directory(path, ec))
    throw UsageError("--" + option + ": cannot write '" + path + "': not a file name");
  if (!folder.empty() && !fs::is_directory(folder, ec))
    throw UsageError("--" + option + ": cannot write '" + path + "': folder '" + folder.string() + "' does not exist");
}

}  // namespace quadsteer::cli
