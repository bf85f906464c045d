// The subcommands of the `quadsteer` CLI. Exit codes, for every subcommand:
// 0 success, 1 internal error, 2 bad input (message on stderr), 3 a valid problem without a solution.
#pragma once

#include <string>
#include <vector>

#include "args.hpp"
#include "quadsteer/io/benchmark_import.hpp"
#include "quadsteer/io/scenario_json.hpp"
#include "quadsteer/plan/planner.hpp"
#include "quadsteer/tracking/tracker.hpp"

namespace quadsteer::cli {

constexpr int kExitOk = 0;
constexpr int kExitInternal = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitNoSolution = 3;

struct Command {
  CommandSpec spec;
  int (*run)(const Args&);
};

const std::vector<Command>& all_commands();

Command check_command();
Command curve_command();
Command plan_command();
Command bench_command();
Command sweep_command();
Command import_command();
Command bench_external_command();
Command track_command();

/// Applies --modes, --heuristic and --mode-selection (those of them `args` has) to `s` through the scenario
/// reader's planner rules; problems are usage errors naming the option.
void apply_overrides(Scenario& s, const Args& args, const std::string& label);

/// The set named on the command line; UsageError for an unknown name.
io::BenchmarkSet benchmark_set_argument(const std::string& name);
/// --robot, --scale and --index as import options.
io::ImportOptions import_options(const Args& args);
/// Imports one benchmark case and reads the scenario back through the scenario reader (what `import` writes is
/// what `plan` reads); with `report_warnings` the importer's and the reader's warnings go to stderr.
io::ImportedScenario checked_import(io::BenchmarkSet set, const std::string& file, const io::ImportOptions& options,
                                   bool report_warnings);

/// The scenario as the Ackermann-only baseline plans it (modes = [ackermann], start and goal modes ackermann).
Scenario baseline_scenario(const Scenario& s);

/// plan's summary line of a plan of `s`: "NAME: success, length …" or "NAME: no path (REASON), …".
std::string plan_summary(const Scenario& s, const PlanResult& r);

/// Writes `content` to `path`; a UsageError naming --`option` when it cannot.
void write_file(const std::string& option, const std::string& path, const std::string& content);
/// A UsageError naming --`option` unless `path` names a file in a folder that exists (checked before the work).
void check_output_path(const std::string& option, const std::string& path);

/// Why a tracked run failed, in words ("collision at t = 4.57 s; …"); "" when it succeeded (track and sweep --track).
std::string tracking_failure(const tracking::TrackingMetrics& m, const tracking::TrackingOptions& options);

/// Loads a scenario file, printing its warnings to stderr; throws InputError on bad input.
io::ScenarioLoad load_scenario_reporting_warnings(const std::string& path);

}  // namespace quadsteer::cli
