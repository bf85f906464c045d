// quadsteer plan: plan one scenario with the multi-modal planner (or the Ackermann-only baseline) and write
// the result as JSON, CSV and an SVG figure that also shows the baseline.
#include <cstdio>
#include <cstring>
#include <iostream>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "table.hpp"
#include "quadsteer/io/path_csv.hpp"
#include "quadsteer/io/result_json.hpp"
#include "quadsteer/io/svg.hpp"
#include "quadsteer/io/trajectory_csv.hpp"
#include "quadsteer/plan/planner.hpp"
#include "quadsteer/world/world.hpp"

namespace quadsteer::cli {

namespace {

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::string item;
  for (const char c : text + ",") {
    if (c != ',') {
      if (c != ' ') item += c;
      continue;
    }
    out.push_back(item);
    item.clear();
  }
  return out;
}

std::string issues_text(const InputError& e) {
  std::string out;
  for (const InputIssue& issue : e.issues()) out += (out.empty() ? "" : "; ") + issue.message;
  return out;
}

}  // namespace

/// Applies --objective, --modes, --heuristic and --mode-selection through the scenario reader's planner rules, so
/// they are validated exactly like a scenario's "planner" keys. Problems are usage errors naming the option.
void apply_overrides(Scenario& s, const Args& args, const std::string& label) {
  struct Override {
    const char* option;
    const char* key;
  };
  for (const Override& o : {Override{"objective", "objective"}, Override{"modes", "modes"},
                            Override{"heuristic", "heuristic"}, Override{"mode-selection", "mode_selection"}}) {
    const auto text = args.value(o.option);
    if (!text) continue;
    nlohmann::json overrides = nlohmann::json::object();
    if (std::string(o.key) == "modes") {
      overrides[o.key] = nlohmann::json::array();
      if (!text->empty())
        for (const std::string& m : split_list(*text)) overrides[o.key].push_back(m);
    } else {
      overrides[o.key] = *text;
    }
    std::vector<InputIssue> warnings;
    try {
      io::apply_planner_overrides(s.planner, overrides, label, warnings);
    } catch (const InputError& e) {
      throw UsageError("--" + std::string(o.option) + ": " + issues_text(e));
    }
  }
  // The start and goal modes must still be enabled.
  const std::vector<InputIssue> issues = io::scenario_consistency_issues(s, label);
  if (issues.empty()) return;
  if (args.value("modes")) {
    std::string text;
    for (const InputIssue& issue : issues) text += (text.empty() ? "" : "; ") + issue.path + " " + issue.message;
    throw UsageError("--modes " + *args.value("modes") + ": " + text + " (" + label + ")");
  }
  throw InputError(issues);
}

/// The paper's baseline for scenario `s`: the same search with ackermann as its only mode. The start and
/// a set goal mode are forced to ackermann (the baseline robot starts in ackermann whatever start.mode says).
Scenario baseline_scenario(const Scenario& s) {
  Scenario b = s;
  b.planner.modes = {Mode::ackermann};
  b.start_mode = Mode::ackermann;
  if (b.goal_mode) b.goal_mode = Mode::ackermann;
  return b;
}

/// What stopped the plan's searches, in words.
std::string stop_text(const PlanResult& r) {
  switch (r.stopped_by()) {
    case StopCause::none: return r.search.converged ? "no cheaper path left" : "search complete";
    case StopCause::improvement: return "improvement budget spent";
    case StopCause::gap: return "proved within max_gap";
    case StopCause::expansions: return "expansion budget spent";
    case StopCause::time: return "time limit reached";
    case StopCause::cancelled: return "cancelled";
  }
  return "";
}

std::string plan_summary(const Scenario& s, const PlanResult& r) {
  char buf[512];
  if (r.success) {
    const PathMetrics& m = r.path.metrics;
    const bool for_time = s.planner.objective == Objective::time;
    // The gap and the first path are in the objective's units: metres of cost, or seconds of driving.
    const std::string objective =
        for_time ? formatted(", drive time %.2f s", m.drive_time) +
                       formatted(" (within %.1f %% of the fastest possible, proved)", 100.0 * r.gap)
                 : formatted(" (within %.1f %% of the best possible, proved)", 100.0 * r.gap);
    std::snprintf(buf, sizeof buf,
                  "success, length %.2f m, cost %.2f%s, %d %s, %d %s, %d expansions, %.1f ms (first path %.2f%s at %d %s; "
                  "%s%s)",
                  m.length, m.cost, objective.c_str(), m.switches, m.switches == 1 ? "switch" : "switches", m.reversals,
                  m.reversals == 1 ? "reversal" : "reversals", r.expansions, r.time_ms, r.first_cost, for_time ? " s" : "",
                  r.first_expansions, r.first_expansions == 1 ? "expansion" : "expansions", stop_text(r).c_str(),
                  r.source == PathSource::single_mode ? "; the single-mode search's path was cheaper" : "");
    if (r.refinement.replaced > 0) {
      const std::size_t used = std::strlen(buf);
      std::snprintf(buf + used, sizeof buf - used, for_time ? "; refined from %.2f s (%d %s re-connected)"
                                                            : "; refined from %.2f (%d %s re-connected)",
                    for_time ? r.refinement.drive_time_before : r.refinement.cost_before, r.refinement.replaced,
                    r.refinement.replaced == 1 ? "stretch" : "stretches");
    }
    if (r.trajectory) {
      const trajectory::TrajectoryMetrics& t = r.trajectory->metrics;
      const std::size_t used = std::strlen(buf);
      std::snprintf(buf + used, sizeof buf - used, "; drives in %.2f s (raw path %.2f s), %d of %zu segments smoothed",
                    t.execution_time, t.raw_execution_time, t.smoothed_segments, r.trajectory->segments.size());
    }
  } else if (!r.message.empty()) {
    std::snprintf(buf, sizeof buf, "no path (%s: %s), %d expansions, %.1f ms", std::string(reason_name(r.reason)).c_str(),
                  r.message.c_str(), r.expansions, r.time_ms);
  } else {
    std::snprintf(buf, sizeof buf, "no path (%s), %d expansions, %.1f ms", std::string(reason_name(r.reason)).c_str(),
                  r.expansions, r.time_ms);
  }
  return s.name + ": " + buf;
}

namespace {

int run_plan(const Args& args) {
  const std::string& file = args.positional.at(0);
  const io::ScenarioLoad load = load_scenario_reporting_warnings(file);
  if (args.flag("baseline") && args.value("modes"))
    throw UsageError("--baseline plans with ackermann only; it cannot be combined with --modes");

  Scenario multimodal = load.scenario;
  apply_overrides(multimodal, args, file);
  if (args.flag("no-trajectory")) {
    if (args.value("trajectory-csv")) throw UsageError("--trajectory-csv needs the trajectory: drop --no-trajectory");
    multimodal.trajectory.enabled = false;
  }
  // Every output is checked before the work, so that a missing folder is not found after seconds of planning.
  for (const char* option : {"out", "csv", "trajectory-csv", "svg"})
    if (const auto path = args.value(option)) check_output_path(option, *path);
  const Scenario baseline = baseline_scenario(multimodal);
  const bool want_baseline = args.flag("baseline");
  const Scenario& planned = want_baseline ? baseline : multimodal;

  const PlanResult result = plan_scenario(planned, args.flag("trace"));
  std::cout << plan_summary(planned, result) << "\n";
  std::cout.flush();

  if (const auto out = args.value("out"))
    write_file("out", *out, io::plan_result_to_string(result, planned, want_baseline ? "baseline" : "multi-modal"));
  if (const auto csv = args.value("csv")) write_file("csv", *csv, io::path_to_csv(result.path));
  if (const auto csv = args.value("trajectory-csv")) {
    if (!result.trajectory && result.success)
      throw UsageError("--trajectory-csv: the scenario turns the trajectory off (trajectory.enabled is false)");
    // No path, no trajectory: the file holds the header only, as --csv does.
    write_file("trajectory-csv", *csv,
               result.trajectory ? io::trajectory_to_csv(*result.trajectory) : std::string(io::kTrajectoryCsvHeader) + "\n");
  }
  if (const auto svg = args.value("svg")) {
    // The figure always compares the multi-modal path with the baseline.
    const PlanResult mm = want_baseline ? plan_scenario(multimodal, false) : result;
    const PlanResult base = want_baseline ? result : plan_scenario(baseline, false);
    write_file("svg", *svg, io::plan_svg(multimodal, mm, &base));
  }
  if (result.reason == FailureReason::invalid_path) return kExitInternal;  // a defect, not an unsolvable problem
  return result.success ? kExitOk : kExitNoSolution;
}

}  // namespace

Command plan_command() {
  return {{"plan",
           "quadsteer plan SCENARIO.json [--objective cost|time] [--modes a,b,…] [--heuristic paper|cost|admissible] "
           "[--mode-selection all|heuristic] [--out result.json] [--svg fig.svg] [--csv path.csv] "
           "[--trajectory-csv trajectory.csv] [--no-trajectory] [--trace] [--baseline]",
           "Plan one scenario; print a summary, write the result as JSON, CSV or an SVG figure.\n"
           "Plans with the multi-modal Hybrid A* (or --baseline: ackermann only) and prints one line: length,\n"
           "cost, switches, reversals, expansions, time, the first path's cost and what ended the search, the\n"
           "searched path's cost when refinement lowered it, then the trajectory's execution time (smoothed,\n"
           "timed within v_max, a_max and the wheels' steering rate; docs/trajectory.md) against the raw path's.\n"
           "Exit 0 with a path, 3 when none was found (--out is still written, with success false and the\n"
           "reason), 2 on bad input, 1 when the planner's own check rejected its path (a defect: the message\n"
           "says why).",
           {{"objective", "WHAT", "cost (the paper's) or time (the raw path's driving time); overrides planner.objective"},
            {"modes", "LIST", "enabled modes, comma-separated (ackermann,lateral,parallel,spin); overrides planner.modes"},
            {"heuristic", "KIND", "paper, cost or admissible; overrides planner.heuristic"},
            {"mode-selection", "HOW", "all or heuristic; overrides planner.mode_selection"},
            {"out", "FILE", "write the result JSON (docs/result-format.md)"},
            {"svg", "FILE", "draw the path and the Ackermann-only baseline (planned for the figure) as SVG"},
            {"csv", "FILE", "write the waypoints as CSV"},
            {"trajectory-csv", "FILE", "write the trajectory's samples as CSV (docs/result-format.md)"},
            {"no-trajectory", "", "skip the trajectory back-end (no \"trajectory\" in the result)"},
            {"trace", "", "record the search trace into the result JSON (\"trace\", \"trace_generated\", \"trace_connections\")"},
            {"baseline", "", "plan the Ackermann-only baseline (paper's Hybrid A*) instead of the multi-modal planner"}},
           1,
           1},
          run_plan};
}

}  // namespace quadsteer::cli
