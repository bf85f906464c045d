// quadsteer bench: the paper's Table III over a set of scenarios — baseline Hybrid A* (ackermann only)
// against the multi-modal planner, plus the multi-modal planner with mode_selection "all" and "heuristic".
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "quadsteer/benchmark.hpp"
#include "quadsteer/planner.hpp"
#include "quadsteer/world.hpp"

namespace quadsteer::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// One planner configuration run `repeat` times on one scenario.
struct Run {
  PlanResult result;             ///< the first run's result (the search is deterministic)
  std::vector<double> times_ms;  ///< steady_clock time around each plan() call
  double median_ms = 0.0;
};

struct ScenarioBench {
  std::string file;
  Scenario scenario;
  Run baseline, multimodal, all, heuristic;
};

Run run(const Scenario& s, const World& world, int repeat) {
  const HybridAStar planner(world, s.planner);
  TimedPlans timed = time_plans(planner, plan_request(s), repeat);
  Run out;
  out.result = std::move(timed.first);
  out.times_ms = std::move(timed.times_ms);
  out.median_ms = median(out.times_ms);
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

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string ms_text(double ms) { return fmt(ms < 10 ? "%.2f" : "%.1f", ms); }

/// The cells of one run: length, cost, [switches], [reversals], expansions, median ms. A failed plan shows
/// its reason in place of the length.
std::vector<std::string> cells(const Run& r, bool switches, bool reversals) {
  std::vector<std::string> c;
  const PlanResult& p = r.result;
  const PathMetrics& m = p.path.metrics;
  if (p.success) {
    c.push_back(fmt("%.2f", m.length));
    c.push_back(fmt("%.2f", m.cost));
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
  return c;
}

void print_row(const std::vector<std::string>& cells) {
  std::string line = "|";
  for (const std::string& c : cells) line += " " + c + " |";
  std::cout << line << "\n";
}

void print_markdown(const std::vector<ScenarioBench>& benches, int repeat) {
  const std::vector<std::string> header{
      "Scenario", "Hybrid A* length [m]", "cost", "reversals", "expansions", "median ms",
      "Multi-modal length [m]", "cost", "switches", "reversals", "expansions", "median ms",
      "all: length", "all: cost", "all: switches", "all: expansions", "all: median ms",
      "heuristic: length", "heuristic: cost", "heuristic: switches", "heuristic: expansions", "heuristic: median ms"};
  print_row(header);
  std::vector<std::string> rule{":---"};
  for (std::size_t i = 1; i < header.size(); ++i) rule.push_back("---:");
  print_row(rule);
  for (const ScenarioBench& b : benches) {
    std::vector<std::string> row{b.scenario.name};
    for (const auto& part : {cells(b.baseline, false, true), cells(b.multimodal, true, true),
                             cells(b.all, true, false), cells(b.heuristic, true, false)})
      row.insert(row.end(), part.begin(), part.end());
    print_row(row);
  }
  std::cout << "\nHybrid A*: ackermann only. Multi-modal: each scenario's planner settings; \"all\" and \"heuristic\": "
               "the same with that planner.mode_selection. Times: median of "
            << repeat << (repeat == 1 ? " run" : " runs")
            << " around plan(), after one untimed warm-up plan. A failed plan shows its reason in place of the length.\n";
  std::cout.flush();
}

// ---- JSON ------------------------------------------------------------------------------------------

json run_json(const Run& r) {
  const PlanResult& p = r.result;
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
          {"times_ms", r.times_ms}};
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

int run_bench(const Args& args) {
  const int repeat = args.integer("repeat").value_or(5);
  // As the module's benchmarkPlan: a bench that cannot end in a working day is a typo, not a request.
  if (repeat < 1 || repeat > 100000)
    throw UsageError("--repeat: must be from 1 to 100000, got " + std::to_string(repeat));

  // Load everything first: a bad file stops the bench before any planning.
  std::vector<ScenarioBench> benches;
  for (const std::string& file : scenario_files(args.positional)) {
    ScenarioBench b;
    b.file = file;
    b.scenario = load_scenario_reporting_warnings(file).scenario;
    benches.push_back(std::move(b));
  }

  for (ScenarioBench& b : benches) {
    const Scenario& s = b.scenario;
    const World world(s.map, s.robot);
    b.baseline = run(baseline_scenario(s), world, repeat);
    Scenario all = s, heuristic = s;
    all.planner.mode_selection = ModeSelection::all;
    heuristic.planner.mode_selection = ModeSelection::heuristic;
    b.all = run(all, world, repeat);
    b.heuristic = run(heuristic, world, repeat);
    b.multimodal = s.planner.mode_selection == ModeSelection::all ? b.all : b.heuristic;
  }

  if (args.flag("json")) print_json(benches, repeat);
  else print_markdown(benches, repeat);
  return kExitOk;
}

}  // namespace

Command bench_command() {
  return {{"bench", "quadsteer bench [DIR or SCENARIO.json …] [--repeat N] [--json]",
           "Benchmark scenarios as in the paper's Table III (baseline against multi-modal).\n"
           "For each scenario plan with the Ackermann-only baseline and with the multi-modal planner (its\n"
           "own settings, and with mode_selection \"all\" and \"heuristic\"); print length, cost, switches,\n"
           "reversals, expansions and the median planning time as a Markdown table (or JSON). Default: every\n"
           "*.json in scenarios/. Exit 0 when the bench ran (failed plans are rows with their reason), 2 on\n"
           "bad input.",
           {{"repeat", "N", "plan each configuration N times (after one untimed warm-up) and report the median time (default 5)"},
            {"json", "", "print the results as JSON instead of a Markdown table"}},
           0,
           -1},
          run_bench};
}

}  // namespace quadsteer::cli
