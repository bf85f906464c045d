// quadsteer bench: the paper's Table III over a set of scenarios — baseline Hybrid A* (ackermann only)
// against the multi-modal planner, plus the multi-modal planner with mode_selection "all" and "heuristic"; and for
// each, its path's execution time as a trajectory (smoothed, and raw) and the back-end's share of the planning time.
// With --track: what the back-end buys a controller, the raw path and the smoothed trajectory of each multi-modal plan
// tracked by the simulated robot (tracking/tracker.hpp, default disturbances, seed 1).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "quadsteer/io/tracking_json.hpp"
#include "quadsteer/plan/planner.hpp"
#include "quadsteer/tools/benchmark.hpp"
#include "quadsteer/tracking/tracker.hpp"
#include "quadsteer/world/world.hpp"
#include "table.hpp"

namespace quadsteer::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// One planner configuration run `repeat` times on one scenario.
struct Run {
  PlanResult result;             ///< the first run's result (the search is deterministic)
  std::vector<double> times_ms;  ///< steady_clock time around each plan() call
  double median_ms = 0.0;
  /// The first result's trajectory, when it has a path and the scenario's trajectory.enabled is set.
  std::optional<trajectory::Trajectory> trajectory;
  std::vector<double> backend_times_ms;  ///< steady_clock time around each make_trajectory() call
  double backend_median_ms = 0.0;
  /// The back-end's median time over the plan's median time (0 when the plan took no measurable time).
  double backend_share() const { return median_ms > 0 ? backend_median_ms / median_ms : 0.0; }
};

struct ScenarioBench {
  std::string file;
  Scenario scenario;
  Run baseline, multimodal, all, heuristic;
};

Run run(const Scenario& s, const World& world, int repeat) {
  const HybridAStar planner(world, planner_config(s));
  TimedPlans timed = time_plans(planner, plan_request(s), repeat);
  Run out;
  out.result = std::move(timed.first);
  out.times_ms = std::move(timed.times_ms);
  out.median_ms = median(out.times_ms);
  if (out.result.success && s.trajectory.enabled) {
    TimedTrajectories back_end = time_trajectories(out.result.path, world, s.trajectory, repeat);
    out.trajectory = std::move(back_end.first);
    out.backend_times_ms = std::move(back_end.times_ms);
    out.backend_median_ms = median(out.backend_times_ms);
  }
  return out;
}

/// Scenario files: each directory argument contributes its *.json files (sorted), each file itself.
std::vector<std::string> scenario_files(const std::vector<std::string>& args) {
  std::vector<std::string> inputs = args;
  if (inputs.empty()) inputs.push_back("scenarios");
  std::vector<std::string> files;
  for (const std::string& in : inputs) {
    std::error_code ec;
    if (fs::is_directory(in, ec)) {
      std::vector<std::string> found;
      for (const auto& entry : fs::directory_iterator(in, ec))
        if (entry.is_regular_file() && entry.path().extension() == ".json") found.push_back(entry.path().string());
      std::sort(found.begin(), found.end());
      if (found.empty()) throw UsageError("no scenario files (*.json) in directory '" + in + "'");
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::exists(in, ec)) {
      files.push_back(in);
    } else {
      throw UsageError("'" + in + "' does not exist" +
                       (args.empty() ? " (run from the project folder, or name scenario files or folders)" : ""));
    }
  }
  return files;
}

// ---- Markdown --------------------------------------------------------------------------------------

std::string ms_text(double ms) { return formatted(ms < 10 ? "%.2f" : "%.1f", ms); }

/// "–" without a trajectory (failed plan, or the scenario turns the back-end off).
std::string seconds_text(const Run& r, double seconds) { return r.trajectory ? formatted("%.2f", seconds) : "–"; }

/// The trajectory's cells: execution time [s], and with `details` the raw path's and the back-end's time and share.
std::vector<std::string> trajectory_cells(const Run& r, bool details) {
  const trajectory::TrajectoryMetrics* m = r.trajectory ? &r.trajectory->metrics : nullptr;
  std::vector<std::string> c{seconds_text(r, m ? m->execution_time : 0.0)};
  if (!details) return c;
  c.push_back(seconds_text(r, m ? m->raw_execution_time : 0.0));
  c.push_back(m ? ms_text(r.backend_median_ms) + " ms = " + formatted("%.1f", 100.0 * r.backend_share()) + " %"
                : "–");
  return c;
}

/// The cells of one run: length, cost, [switches], [reversals], expansions, median ms, exec s, [raw exec s, back-end].
/// A failed plan shows its reason in place of the length.
std::vector<std::string> cells(const Run& r, bool switches, bool reversals, bool trajectory_details) {
  std::vector<std::string> c;
  const PlanResult& p = r.result;
  const PathMetrics& m = p.path.metrics;
  if (p.success) {
    c.push_back(formatted("%.2f", m.length));
    c.push_back(formatted("%.2f", m.cost));
    if (switches) c.push_back(std::to_string(m.switches));
    if (reversals) c.push_back(std::to_string(m.reversals));
  } else {
    c.push_back(std::string(reason_name(p.reason)));
    c.push_back("–");
    if (switches) c.push_back("–");
    if (reversals) c.push_back("–");
  }
  c.push_back(std::to_string(p.expansions));
  c.push_back(ms_text(r.median_ms));
  const std::vector<std::string> t = trajectory_cells(r, trajectory_details);
  c.insert(c.end(), t.begin(), t.end());
  return c;
}

void print_markdown(const std::vector<ScenarioBench>& benches, int repeat) {
  const std::vector<std::string> header{
      "Scenario", "Hybrid A* length [m]", "cost", "reversals", "expansions", "median ms",
      "exec [s]", "raw exec [s]", "back-end",
      "Multi-modal length [m]", "cost", "switches", "reversals", "expansions", "median ms",
      "exec [s]", "raw exec [s]", "back-end",
      "all: length", "all: cost", "all: switches", "all: expansions", "all: median ms", "all: exec [s]",
      "heuristic: length", "heuristic: cost", "heuristic: switches", "heuristic: expansions", "heuristic: median ms",
      "heuristic: exec [s]"};
  print_header(header);
  for (const ScenarioBench& b : benches) {
    std::vector<std::string> row{b.scenario.name};
    for (const auto& part : {cells(b.baseline, false, true, true), cells(b.multimodal, true, true, true),
                             cells(b.all, true, false, false), cells(b.heuristic, true, false, false)})
      row.insert(row.end(), part.begin(), part.end());
    print_row(row);
  }
  std::cout << "\nHybrid A*: ackermann only. Multi-modal: each scenario's planner settings; \"all\" and \"heuristic\": "
               "the same with that planner.mode_selection. Times: median of "
            << repeat << (repeat == 1 ? " run" : " runs")
            << " around plan(), after one untimed warm-up plan. A failed plan shows its reason in place of the length.\n"
               "exec: the path's execution time as a trajectory (smoothed per segment, within v_max, a_max and the "
               "wheels' steering rate); raw exec: the raw path driven within the same limits; back-end: the median "
               "time of make_trajectory() over as many runs (after one untimed), and its share of the median planning "
               "time. \"–\": no path, or the scenario's trajectory.enabled is false.\n";
  std::cout.flush();
}

// ---- JSON ------------------------------------------------------------------------------------------

json run_json(const Run& r) {
  const PlanResult& p = r.result;
  const std::optional<trajectory::Trajectory>& t = r.trajectory;
  return {{"success", p.success},
          {"reason", std::string(reason_name(p.reason))},
          {"length", p.path.metrics.length},
          {"cost", p.path.metrics.cost},
          {"switches", p.path.metrics.switches},
          {"reversals", p.path.metrics.reversals},
          {"expansions", p.expansions},
          {"first_cost", p.first_cost},
          {"first_expansions", p.first_expansions},
          {"stopped_by", std::string(stop_name(p.stopped_by()))},
          {"produced_by", source_name(p.source)},
          {"median_ms", r.median_ms},
          {"times_ms", r.times_ms},
          {"execution_time", t ? json(t->metrics.execution_time) : json(nullptr)},
          {"raw_execution_time", t ? json(t->metrics.raw_execution_time) : json(nullptr)},
          {"smoothed_segments", t ? json(t->metrics.smoothed_segments) : json(nullptr)},
          {"backend_median_ms", t ? json(r.backend_median_ms) : json(nullptr)},
          {"backend_times_ms", r.backend_times_ms},
          {"backend_share", t ? json(r.backend_share()) : json(nullptr)}};
}

json modes_json(const std::vector<Mode>& modes) {
  json out = json::array();
  for (const Mode m : modes) out.push_back(std::string(mode_name(m)));
  return out;
}

void print_json(const std::vector<ScenarioBench>& benches, int repeat) {
  json out = {{"repeat", repeat}, {"scenarios", json::array()}};
  for (const ScenarioBench& b : benches) {
    const PlannerConfig& cfg = b.scenario.planner;
    out["scenarios"].push_back(
        {{"scenario", b.scenario.name},
         {"file", b.file},
         {"modes", modes_json(cfg.modes)},
         {"mode_selection", cfg.mode_selection == ModeSelection::all ? "all" : "heuristic"},
         {"baseline", run_json(b.baseline)},
         {"multimodal", run_json(b.multimodal)},
         {"mode_selection_all", run_json(b.all)},
         {"mode_selection_heuristic", run_json(b.heuristic)}});
  }
  std::cout << out.dump(2) << "\n";
  std::cout.flush();
}

// ---- --track ----------------------------------------------------------------------------------------

/// One trajectory of a plan tracked `repeat` times (the runs are identical but for their time).
struct TrackedRun {
  tracking::TrackingResult result;  ///< the first run
  double median_ms = 0.0;           ///< of the runs' metrics.time_ms
};

struct TrackBench {
  std::string file;
  Scenario scenario;
  PlanResult plan;  ///< the multi-modal plan, with its smoothed trajectory
  std::optional<TrackedRun> raw, smoothed;
};

TrackedRun track_repeatedly(const trajectory::Trajectory& trajectory, const World& world, int repeat) {
  TrackedRun out;
  std::vector<double> times;
  for (int k = 0; k < repeat; ++k) {
    tracking::TrackingResult r = tracking::track(trajectory, world, tracking::TrackingOptions{});
    times.push_back(r.metrics.time_ms);
    if (k == 0) out.result = std::move(r);
  }
  out.median_ms = median(times);
  return out;
}

/// "ok", or what failed: "collision", "not settled", "goal missed".
std::string verdict(const tracking::TrackingMetrics& m) {
  if (m.success) return "ok";
  if (m.collision) return "collision";
  return m.settled ? "goal missed" : "not settled";
}

/// result, mean and max lateral [cm], mean and max longitudinal [cm], goal error [cm], completion and planned [s].
std::vector<std::string> tracked_cells(const std::optional<TrackedRun>& r) {
  if (!r) return std::vector<std::string>(8, "–");
  const tracking::TrackingMetrics& m = r->result.metrics;
  const tracking::ErrorStats& e = m.overall;
  return {verdict(m),
          formatted("%.2f", 100.0 * e.mean_lateral),
          formatted("%.2f", 100.0 * e.max_lateral),
          formatted("%.2f", 100.0 * e.mean_longitudinal),
          formatted("%.2f", 100.0 * e.max_longitudinal),
          formatted("%.2f", 100.0 * m.goal_position_error),
          formatted("%.2f", m.completion_time),
          formatted("%.2f", m.planned_time)};
}

void print_track_markdown(const std::vector<TrackBench>& benches, int repeat) {
  std::vector<std::string> header{"Scenario"};
  for (const char* part : {"raw", "smoothed"})
    for (const char* column : {"result", "mean lat [cm]", "max lat [cm]", "mean long [cm]", "max long [cm]",
                               "goal err [cm]", "completion [s]", "planned [s]"})
      header.push_back(std::string(part) + ": " + column);
  header.push_back("tracking ms (raw / smoothed)");
  print_header(header);
  for (const TrackBench& b : benches) {
    std::vector<std::string> row{b.scenario.name};
    if (!b.plan.success) row[0] += " (" + std::string(reason_name(b.plan.reason)) + ")";
    for (const auto& part : {tracked_cells(b.raw), tracked_cells(b.smoothed)})
      row.insert(row.end(), part.begin(), part.end());
    row.push_back(b.raw && b.smoothed ? ms_text(b.raw->median_ms) + " / " + ms_text(b.smoothed->median_ms) : "–");
    print_row(row);
  }
  const tracking::TrackingOptions defaults;
  std::cout << "\nEach scenario's multi-modal plan, tracked in closed loop by the simulated robot: raw, the raw path "
               "(trajectory.smooth false); smoothed, the trajectory as planned. Disturbances \""
            << tracking::noise_name(defaults.noise) << "\", seed " << defaults.seed
            << ". Errors: mean and max of |error| over every control step, in the reference's frame of travel; goal "
               "err: where the robot came to rest, from the trajectory's end; completion: when it came to rest, "
               "against the planned execution time. result: ok, collision, not settled or goal missed. Times: median "
               "of "
            << repeat << (repeat == 1 ? " run" : " runs")
            << " of track(). \"–\": no plan. A scenario whose plan failed shows its reason.\n";
  std::cout.flush();
}

void print_track_json(const std::vector<TrackBench>& benches, int repeat) {
  const tracking::TrackingOptions defaults;
  json out = {{"repeat", repeat}, {"options", io::tracking_options_to_json(defaults)}, {"scenarios", json::array()}};
  for (const TrackBench& b : benches) {
    auto run_json = [](const std::optional<TrackedRun>& r) -> json {
      if (!r) return nullptr;
      json m = io::tracking_result_to_json(r->result)["metrics"];
      m["median_ms"] = r->median_ms;
      return m;
    };
    out["scenarios"].push_back({{"scenario", b.scenario.name},
                                {"file", b.file},
                                {"success", b.plan.success},
                                {"reason", std::string(reason_name(b.plan.reason))},
                                {"raw", run_json(b.raw)},
                                {"smoothed", run_json(b.smoothed)}});
  }
  std::cout << out.dump(2) << "\n";
  std::cout.flush();
}

int run_track_bench(std::vector<TrackBench> benches, int repeat, bool as_json) {
  for (std::size_t i = 0; i < benches.size(); ++i) {
    TrackBench& b = benches[i];
    Scenario s = b.scenario;
    s.trajectory.enabled = true;
    s.trajectory.smooth = true;
    b.plan = plan_scenario(s);
    if (b.plan.success && b.plan.trajectory) {
      const World world(s.map, s.robot);
      trajectory::TrajectoryOptions raw_options = s.trajectory;
      raw_options.smooth = false;  // as `quadsteer track --raw` plans it
      b.raw = track_repeatedly(trajectory::make_trajectory(b.plan.path, world, raw_options), world, repeat);
      b.smoothed = track_repeatedly(*b.plan.trajectory, world, repeat);
    }
    std::fprintf(stderr, "[%zu/%zu] %s: %s\n", i + 1, benches.size(), s.name.c_str(),
                 b.raw ? ("raw " + verdict(b.raw->result.metrics) + ", smoothed " + verdict(b.smoothed->result.metrics)).c_str()
                       : ("no plan (" + std::string(reason_name(b.plan.reason)) + ")").c_str());
  }
  if (as_json) print_track_json(benches, repeat);
  else print_track_markdown(benches, repeat);
  return kExitOk;
}

int run_bench(const Args& args) {
  const int repeat = args.integer("repeat").value_or(5);
  // As the module's benchmarkPlan: a bench that cannot end in a working day is a typo, not a request.
  if (repeat < 1 || repeat > 100000)
    throw UsageError("--repeat: must be from 1 to 100000, got " + std::to_string(repeat));

  // Load everything first: a bad file stops the bench before any planning.
  if (args.flag("track")) {
    std::vector<TrackBench> benches;
    for (const std::string& file : scenario_files(args.positional))
      benches.push_back({file, load_scenario_reporting_warnings(file).scenario, {}, {}, {}});
    return run_track_bench(std::move(benches), repeat, args.flag("json"));
  }
  std::vector<ScenarioBench> benches;
  for (const std::string& file : scenario_files(args.positional)) {
    ScenarioBench b;
    b.file = file;
    b.scenario = load_scenario_reporting_warnings(file).scenario;
    benches.push_back(std::move(b));
  }

  for (std::size_t i = 0; i < benches.size(); ++i) {
    ScenarioBench& b = benches[i];
    const Scenario& s = b.scenario;
    const World world(s.map, s.robot);
    b.baseline = run(baseline_scenario(s), world, repeat);
    Scenario all = s, heuristic = s;
    all.planner.mode_selection = ModeSelection::all;
    heuristic.planner.mode_selection = ModeSelection::heuristic;
    b.all = run(all, world, repeat);
    b.heuristic = run(heuristic, world, repeat);
    b.multimodal = s.planner.mode_selection == ModeSelection::all ? b.all : b.heuristic;
    // A bench of the nine scenarios runs tens of seconds: a line per scenario as it finishes.
    std::fprintf(stderr, "[%zu/%zu] %s: Hybrid A* %s %s ms, multi-modal %s %s ms\n", i + 1, benches.size(), s.name.c_str(),
                 b.baseline.result.success ? "ok" : std::string(reason_name(b.baseline.result.reason)).c_str(),
                 ms_text(b.baseline.median_ms).c_str(),
                 b.multimodal.result.success ? "ok" : std::string(reason_name(b.multimodal.result.reason)).c_str(),
                 ms_text(b.multimodal.median_ms).c_str());
  }

  if (args.flag("json")) print_json(benches, repeat);
  else print_markdown(benches, repeat);
  return kExitOk;
}

}  // namespace

Command bench_command() {
  return {{"bench", "quadsteer bench [DIR or SCENARIO.json …] [--repeat N] [--track] [--json]",
           "Benchmark scenarios as in the paper's Table III (baseline against multi-modal).\n"
           "For each scenario plan with the Ackermann-only baseline and with the multi-modal planner (its\n"
           "own settings, and with mode_selection \"all\" and \"heuristic\"); print length, cost, switches,\n"
           "reversals, expansions and the median planning time, and the path's execution time as a trajectory\n"
           "(smoothed and raw) with the back-end's share of the planning time, as a Markdown table (or JSON).\n"
           "With --track instead: each multi-modal plan's raw path and smoothed trajectory tracked in closed loop\n"
           "by the simulated robot (default disturbances, seed 1), their errors, goal errors and completion times.\n"
           "Default: every *.json in scenarios/. Exit 0 when the bench ran (failed plans are rows with their\n"
           "reason), 2 on bad input.",
           {{"repeat", "N", "plan each configuration N times (after one untimed warm-up) and report the median time (default 5); the trajectory back-end likewise"},
            {"track", "",
             "track each multi-modal plan's raw path and smoothed trajectory instead (docs/cli.md, \"bench --track\")"},
            {"json", "", "print the results as JSON instead of a Markdown table"}},
           0,
           -1},
          run_bench};
}

}  // namespace quadsteer::cli
