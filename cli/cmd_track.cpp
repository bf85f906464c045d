// quadsteer track: plan one scenario as `quadsteer plan` does, drive its trajectory with the simulated 4WIS robot
// (tracking/tracker.hpp) and report how closely the robot followed it; the plan and the run as JSON, the run's
// samples as CSV, and the plan figure with the tracked path over the trajectory.
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "table.hpp"
#include "quadsteer/io/result_json.hpp"
#include "quadsteer/io/svg.hpp"
#include "quadsteer/io/tracking_csv.hpp"
#include "quadsteer/io/tracking_json.hpp"
#include "quadsteer/tracking/tracker.hpp"
#include "quadsteer/world/world.hpp"

namespace quadsteer::cli {

namespace {

using nlohmann::json;

/// One flag's value through the options reader as the key `key`, so that it is checked as --options' key is (one
/// key: one problem at most).
tracking::TrackingOptions apply_flag(const tracking::TrackingOptions& base, const std::string& option, const json& value,
                                     const char* key) {
  try {
    return io::read_tracking_options(json{{key, value}}, base);
  } catch (const InputError& e) {
    throw UsageError("--" + option + ": " + e.issues().front().message);
  }
}

tracking::TrackingOptions tracking_options(const Args& args) {
  tracking::TrackingOptions options;
  if (const auto text = args.value("options")) {
    json j;
    try {
      j = json::parse(*text);
    } catch (const json::parse_error& e) {
      const std::string what = e.what();  // "[json.exception.parse_error.101] parse error at line 1, column 2: …"
      throw UsageError("--options: not valid JSON: " + what.substr(what.find(']') + 2));
    }
    // Every problem on a line of its own, "error: --options: options.rate: must be …".
    options = io::read_tracking_options(j, options, "--options", "options");
  }
  if (const auto text = args.value("seed")) {
    // A JSON number, so that 12 and 1.2e1 mean what they mean in --options; anything else is shown as typed.
    json seed = json::parse(*text, nullptr, false);
    if (seed.is_discarded() || !seed.is_number()) seed = *text;
    options = apply_flag(options, "seed", seed, "seed");
  }
  if (const auto text = args.value("noise")) options = apply_flag(options, "noise", *text, "noise");
  return options;
}

std::string cm(double metres) { return formatted("%.1f", 100.0 * metres); }

/// The summary line of a run: how closely the robot followed, or why it failed.
std::string tracking_summary(const std::string& name, const tracking::TrackingResult& r, bool raw) {
  const tracking::TrackingMetrics& m = r.metrics;
  const tracking::ErrorStats& e = m.overall;
  return name + ": tracked" + (raw ? " the raw path" : "") + ": " +
         (m.success ? "success" : "failed (" + tracking_failure(r.metrics, r.options) + ")") + ", mean lateral " + cm(e.mean_lateral) +
         " cm (max " + cm(e.max_lateral) + "), mean longitudinal " + cm(e.mean_longitudinal) + " cm (max " +
         cm(e.max_longitudinal) + "), mean heading " + formatted("%.2f", rad_to_deg(e.mean_heading)) + "° (max " +
         formatted("%.2f", rad_to_deg(e.max_heading)) + "), goal error " + cm(m.goal_position_error) + " cm, " +
         formatted("%.2f", m.completion_time) + " s against " + formatted("%.2f", m.planned_time) +
         " s planned, min clearance " + formatted("%.3f", m.min_clearance) + " m, seed " +
         std::to_string(r.options.seed) + ", noise " + std::string(tracking::noise_name(r.options.noise)) + ", " +
         formatted(m.time_ms < 10 ? "%.2f" : "%.1f", m.time_ms) + " ms";
}

int run_track(const Args& args) {
  const std::string& file = args.positional.at(0);
  const io::ScenarioLoad load = load_scenario_reporting_warnings(file);
  Scenario scenario = load.scenario;
  apply_overrides(scenario, args, file);
  const tracking::TrackingOptions options = tracking_options(args);
  try {
    tracking::require_accepted(options);
  } catch (const std::invalid_argument& e) {  // the reader checked each option; this is what their mix refuses
    throw UsageError(std::string("tracking options: ") + e.what());
  }
  for (const char* option : {"out", "csv", "svg"})
    if (const auto path = args.value(option)) check_output_path(option, *path);
  const bool raw = args.flag("raw");
  // As track_scenario plans it, for the outputs that describe the scenario.
  scenario.trajectory.enabled = true;
  if (raw) scenario.trajectory.smooth = false;

  const TrackedPlan tracked = track_scenario(scenario, options, raw);
  const PlanResult& result = tracked.plan;
  const std::optional<tracking::TrackingResult>& run = tracked.run;
  if (run) {
    std::cout << tracking_summary(scenario.name, *run, raw) << "\n";
    if (run->metrics.collision && result.clearance == 0.0)
      std::cerr << "note: the planned trajectory passes " << formatted("%.1f", 100.0 * result.trajectory->metrics.min_clearance)
                << " cm from an obstacle; planner.clearance (e.g. 0.03) plans with a margin the robot can stray into "
                   "(docs/tracking.md)\n";
  } else {
    std::cout << plan_summary(scenario, result) << "; nothing to track\n";
  }
  std::cout.flush();

  if (const auto out = args.value("out")) {
    json j = io::plan_result_to_json(result, scenario, "multi-modal");
    if (run) j["tracking"] = io::tracking_result_to_json(*run);
    write_file("out", *out, j.dump(2) + "\n");
  }
  if (const auto csv = args.value("csv"))
    write_file("csv", *csv, run ? io::tracking_to_csv(*run) : std::string(io::kTrackingCsvHeader) + "\n");
  if (const auto svg = args.value("svg")) {
    io::PlanFigureOptions figure;
    figure.tracking = run ? &*run : nullptr;
    write_file("svg", *svg, io::plan_svg(scenario, result, nullptr, figure));
  }
  return run && run->metrics.success ? kExitOk : kExitInternal;
}

}  // namespace

Command track_command() {
  return {{"track",
           "quadsteer track SCENARIO.json [--seed N] [--noise none|default|high] [--raw] [--options JSON] "
           "[--objective cost|time] [--modes a,b,…] [--heuristic paper|cost|admissible] "
           "[--mode-selection all|heuristic] "
           "[--out result.json] [--csv tracking.csv] [--svg fig.svg]",
           "Plan one scenario and drive its trajectory with a simulated 4WIS robot; print how closely it followed.\n"
           "Plans as `quadsteer plan` does (the multi-modal planner, the same overrides), then tracks the\n"
           "trajectory (or --raw: the raw path, unsmoothed) in closed loop: per-mode controllers driving a robot\n"
           "whose steering lags and is rate-limited, with seeded disturbances (steering offsets, wheel slip, pose\n"
           "estimate noise; docs/tracking.md). Prints one line: the mean and max lateral, longitudinal and\n"
           "heading errors, the goal error, the completion time against the planned one, the tracked footprint's\n"
           "minimum clearance, the seed and the noise. Exit 0 when the robot tracked it (no collision, at rest\n"
           "within settle_time of the planned end, within goal_tolerance of the goal), 1 when the plan failed or\n"
           "the tracking did (the line says why; the outputs are still written), 2 on bad input.",
           {{"seed", "N", "the disturbances' seed, a whole number from 0 to 2^53 (default 1)"},
            {"noise", "LEVEL", "the disturbances: none, default or high (default: default)"},
            {"raw", "", "track the raw path (trajectory.smooth false) instead of the smoothed trajectory"},
            {"options", "JSON",
             "tracking options as a JSON object (docs/result-format.md, \"tracking\"); --seed and --noise override its keys"},
            {"objective", "WHAT", "as plan: cost or time; overrides planner.objective"},
            {"modes", "LIST", "as plan: enabled modes, comma-separated; overrides planner.modes"},
            {"heuristic", "KIND", "as plan: paper, cost or admissible; overrides planner.heuristic"},
            {"mode-selection", "HOW", "as plan: all or heuristic; overrides planner.mode_selection"},
            {"out", "FILE", "write the plan result JSON with the run under \"tracking\" (docs/result-format.md)"},
            {"csv", "FILE", "write the run's samples as CSV (docs/result-format.md, \"Tracking CSV\")"},
            {"svg", "FILE", "draw the plan figure with the tracked path over the trajectory"}},
           1,
           1},
          run_track};
}

std::string tracking_failure(const tracking::TrackingMetrics& m, const tracking::TrackingOptions& options) {
  std::string out;
  auto add = [&](const std::string& why) { out += (out.empty() ? "" : "; ") + why; };
  if (m.collision) add("collision at t = " + formatted("%.2f", m.collision_time) + " s");
  if (!m.settled) add("did not settle within " + formatted("%.1f", options.settle_time) + " s of the planned end");
  if (m.goal_position_error > options.goal_tolerance)
    add("goal error " + formatted("%.1f", 100.0 * m.goal_position_error) + " cm above the tolerance " +
        formatted("%.1f", 100.0 * options.goal_tolerance) + " cm");
  if (out.empty() && !m.success) add("not successful");
  return out;
}

}  // namespace quadsteer::cli
