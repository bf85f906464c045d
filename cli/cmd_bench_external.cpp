// quadsteer bench-external: a public benchmark set (TPCAP, Bench-MR, BARN, MovingAI), every case imported and
// planned by the Ackermann-only baseline and the multi-modal planner within an expansion budget (the clock only as a
// generous safety net, named in the output wherever it stopped a plan), every path checked independently of the
// planner, and the set summarised (docs/benchmarks.md). With --scale-sweep (BARN): the smallest scene scale at which
// each planner still finds a path, world by world.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "quadsteer/io/svg.hpp"
#include "quadsteer/plan/planner.hpp"
#include "quadsteer/tools/benchmark.hpp"
#include "quadsteer/tools/independent_check.hpp"
#include "quadsteer/world/world.hpp"
#include "table.hpp"

namespace quadsteer::cli {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

/// One planner on one case.
struct Attempt {
  bool success = false;
  std::string reason;  ///< the planner's reason, or "check failed" when the independent check refused the path
  std::string check;   ///< what the independent check found wrong
  std::string stopped_by;
  /// The wall-clock limit ended a search, the refinement or the set-up: the result depends on the machine's speed.
  bool time_limited = false;
  double time_ms = 0.0, length = 0.0, cost = 0.0;
  int expansions = 0, switches = 0;
  PlanResult result;
};

struct CaseRun {
  std::string label, file, name;
  Scenario scenario;  ///< as planned (for the figures)
  /// Why no planner could start: the start or goal footprint collides or leaves the map where the importer put
  /// it (MovingAI's point-agent cells next to walls); empty for a case a planner can be asked.
  std::string infeasible;
  double scale = 1.0;
  std::string robot;
  Attempt baseline, multimodal;
};

struct SetRun {
  io::BenchmarkSet set;
  std::vector<CaseRun> cases;
};

/// The default wall-clock limit per plan: a safety net, not the budget. The expansion budget (planner.max_expansions,
/// 200 000 per search) ends every plan of these sets within about 3 s here (docs/benchmarks.md, "Budgets"), so this
/// binds only on a machine some 35 times slower; a plan it stops is named in the output.
constexpr double kDefaultTimeLimitMs = 120000.0;

/// Whether the clock, rather than an expansion budget or the search itself, ended any part of the plan.
bool stopped_by_time(const PlanResult& r) {
  return r.search.stopped_by == StopCause::time || (r.single_mode && r.single_mode->stopped_by == StopCause::time) ||
         r.refinement.stopped_by_time;
}

struct BenchSettings {
  double time_limit_ms = kDefaultTimeLimitMs;
  std::optional<int> max_expansions;
  const Args* args = nullptr;  // --modes, --heuristic, --mode-selection
};

Attempt attempt(const Scenario& s, const World& world) {
  const HybridAStar planner(world, planner_config(s));
  Attempt a;
  a.result = planner.plan(plan_request(s));
  const PlanResult& r = a.result;
  a.time_ms = r.time_ms;
  a.expansions = r.expansions;
  a.reason = std::string(reason_name(r.reason));
  a.stopped_by = std::string(stop_name(r.stopped_by()));
  a.time_limited = stopped_by_time(r);
  if (!r.success) return a;
  a.check = tools::independent_check(s, r.path);
  if (!a.check.empty()) {
    a.reason = "check failed";
    return a;
  }
  a.success = true;
  a.length = r.path.metrics.length;
  a.cost = r.path.metrics.cost;
  a.switches = r.path.metrics.switches;
  return a;
}

/// The case imported, with the bench's budget and planner options applied.
io::ImportedScenario prepared(io::BenchmarkSet set, const io::BenchmarkCase& c, const io::ImportOptions& options,
                              const BenchSettings& settings) {
  io::ImportOptions o = options;
  if (c.index) o.index = c.index;
  io::ImportedScenario imported = checked_import(set, c.file, o, false);
  Scenario& s = imported.scenario;
  s.planner.time_limit_ms = settings.time_limit_ms;
  if (settings.max_expansions) s.planner.max_expansions = *settings.max_expansions;
  apply_overrides(s, *settings.args, c.file);
  return imported;
}

/// A failure's reason, and for budget_exhausted which budget ran out: "budget_exhausted: expansions" (the same on
/// every machine) or "budget_exhausted: time" (not; also when the clock stopped only one of the plan's searches).
std::string failure_text(const Attempt& a) {
  if (a.reason != reason_name(FailureReason::budget_exhausted)) return a.reason;
  return a.reason + ": " + (a.time_limited ? std::string(stop_name(StopCause::time)) : a.stopped_by);
}

std::string attempt_text(const Attempt& a) {
  return (a.success ? std::string("ok") : failure_text(a)) + formatted(" %.1f ms", a.time_ms);
}

CaseRun run_case(io::BenchmarkSet set, const io::BenchmarkCase& c, const io::ImportedScenario& imported,
                 std::size_t number, std::size_t total) {
  const Scenario& s = imported.scenario;
  CaseRun run;
  run.scenario = s;
  run.label = c.label;
  run.file = c.file;
  run.name = s.name;
  run.scale = imported.scale;
  run.robot = std::string(io::import_robot_name(imported.robot));
  const World world(s.map, s.robot);
  if (const auto failure = endpoint_failure(world.footprint(), plan_request(s)))
    run.infeasible = std::string(reason_name(*failure));
  run.baseline = attempt(baseline_scenario(s), world);
  run.multimodal = attempt(s, world);
  std::fprintf(stderr, "[%zu/%zu] %s %s: baseline %s, multi-modal %s\n", number, total,
               std::string(io::benchmark_set_name(set)).c_str(), c.label.c_str(), attempt_text(run.baseline).c_str(),
               attempt_text(run.multimodal).c_str());
  return run;
}

// ---- Summary ---------------------------------------------------------------------------------------------------

std::vector<double> values(const std::vector<CaseRun>& cases, Attempt CaseRun::*which, double Attempt::*field) {
  std::vector<double> out;
  for (const CaseRun& c : cases)
    if ((c.*which).success) out.push_back((c.*which).*field);
  return out;
}

struct PlannerSummary {
  int successes = 0;
  double median_ms = 0, max_ms = 0, median_length = 0, median_switches = 0;
};

PlannerSummary summarise(const std::vector<CaseRun>& cases, Attempt CaseRun::*which) {
  PlannerSummary p;
  std::vector<double> times, switches;
  for (const CaseRun& c : cases) {
    if (!c.infeasible.empty()) continue;
    const Attempt& a = c.*which;
    times.push_back(a.time_ms);
    if (a.success) ++p.successes, switches.push_back(a.switches);
  }
  p.median_ms = median(times);
  p.max_ms = times.empty() ? 0 : *std::max_element(times.begin(), times.end());
  p.median_length = median(values(cases, which, &Attempt::length));
  p.median_switches = median(switches);
  return p;
}

struct SetSummary {
  int feasible = 0;  ///< cases whose start and goal footprints are free
  PlannerSummary baseline, multimodal;
  int both = 0;                 ///< cases both planners solved
  double median_cost_ratio = 0;  ///< multi-modal / baseline over those
  double max_cost_ratio = 0;
  std::vector<std::string> regressions;  ///< multi-modal failed where the baseline succeeded
};

SetSummary summarise(const SetRun& set) {
  SetSummary s;
  s.baseline = summarise(set.cases, &CaseRun::baseline);
  s.multimodal = summarise(set.cases, &CaseRun::multimodal);
  std::vector<double> ratios;
  for (const CaseRun& c : set.cases) {
    s.feasible += c.infeasible.empty();
    if (c.baseline.success && c.multimodal.success) ratios.push_back(c.multimodal.cost / c.baseline.cost);
    if (c.baseline.success && !c.multimodal.success) s.regressions.push_back(c.label);
  }
  s.both = static_cast<int>(ratios.size());
  s.median_cost_ratio = median(ratios);
  s.max_cost_ratio = ratios.empty() ? 0 : *std::max_element(ratios.begin(), ratios.end());
  return s;
}

std::string robot_and_scale(const SetRun& set) {
  if (set.cases.empty()) return "–";
  double lo = set.cases[0].scale, hi = lo;
  for (const CaseRun& c : set.cases) lo = std::min(lo, c.scale), hi = std::max(hi, c.scale);
  const std::string scale = lo == hi ? formatted("%.4g", lo) : formatted("%.4g", lo) + "–" + formatted("%.4g", hi);
  return set.cases[0].robot + ", " + (set.set == io::BenchmarkSet::movingai ? "cell " + scale + " m" : "scale " + scale);
}

std::string failures_text(const std::vector<CaseRun>& cases, Attempt CaseRun::*which) {
  std::string out;
  for (const CaseRun& c : cases)
    if (c.infeasible.empty() && !(c.*which).success)
      out += (out.empty() ? "" : ", ") + c.label + " (" + failure_text(c.*which) + ")";
  return out.empty() ? "none" : out;
}

/// Every plan the wall-clock limit stopped, "tpcap Case4 (Hybrid A*)", or "none".
std::string time_limited_text(const std::vector<SetRun>& sets) {
  std::string out;
  for (const SetRun& set : sets)
    for (const CaseRun& c : set.cases)
      for (const auto& [a, planner] : {std::pair{&c.baseline, "Hybrid A*"}, std::pair{&c.multimodal, "multi-modal"}})
        if (a->time_limited)
          out += (out.empty() ? "" : ", ") + std::string(io::benchmark_set_name(set.set)) + " " + c.label + " (" + planner + ")";
  return out.empty() ? "none" : out;
}

/// The expansion budget per search the cases were planned with: --max-expansions, or the scenarios' own when they
/// agree (nullopt when they do not).
std::optional<int> expansion_budget(const std::vector<SetRun>& sets, const BenchSettings& settings) {
  if (settings.max_expansions) return settings.max_expansions;
  std::optional<int> budget;
  for (const SetRun& set : sets)
    for (const CaseRun& c : set.cases) {
      if (budget && *budget != c.scenario.planner.max_expansions) return std::nullopt;
      budget = c.scenario.planner.max_expansions;
    }
  return budget;
}

std::string expansion_budget_text(const std::vector<SetRun>& sets, const BenchSettings& settings) {
  const std::optional<int> budget = expansion_budget(sets, settings);
  return budget ? std::to_string(*budget) : "the scenarios' planner.max_expansions";
}

void print_markdown(const std::vector<SetRun>& sets, bool per_case, const BenchSettings& settings) {
  const std::vector<std::string> header{
      "Set", "robot", "cases", "feasible", "Hybrid A* solved", "median ms", "max ms", "median length [m]", "Multi-modal solved",
      "median ms", "max ms", "median length [m]", "median cost ratio MM/HA*", "max cost ratio", "median switches",
      "MM fails where HA* succeeds"};
  print_header(header);
  for (const SetRun& set : sets) {
    const SetSummary s = summarise(set);
    const int n = s.feasible;
    print_row({std::string(io::benchmark_set_name(set.set)), robot_and_scale(set), std::to_string(set.cases.size()),
               std::to_string(n),
               std::to_string(s.baseline.successes) + "/" + std::to_string(n),
               formatted("%.1f", s.baseline.median_ms), formatted("%.1f", s.baseline.max_ms),
               formatted("%.2f", s.baseline.median_length),
               std::to_string(s.multimodal.successes) + "/" + std::to_string(n),
               formatted("%.1f", s.multimodal.median_ms), formatted("%.1f", s.multimodal.max_ms),
               formatted("%.2f", s.multimodal.median_length),
               s.both ? formatted("%.3f", s.median_cost_ratio) : "–",
               s.both ? formatted("%.3f", s.max_cost_ratio) : "–", formatted("%.1f", s.multimodal.median_switches),
               std::to_string(s.regressions.size())});
  }
  std::cout << "\nBudget: " << expansion_budget_text(sets, settings) << " expansions per search, and "
            << formatted("%.0f", settings.time_limit_ms)
            << " ms of wall-clock time per plan. Stopped by the time limit (results that depend on this machine's speed, "
               "\"time\" in the case table): "
            << time_limited_text(sets)
            << ".\nTimes: plan() wall time per case (one run, world built beforehand), the only figures that depend on the machine. "
               "Solved: of the feasible cases, those whose start and goal footprints are free where the importer puts them "
               "(times over those too). Cost ratio and switches over the cases both planners solved. Every path passed the independent check "
               "(exact obstacle shapes); one that did not counts as \"check failed\".\n";
  for (const SetRun& set : sets) {
    std::string infeasible;
    for (const CaseRun& c : set.cases)
      if (!c.infeasible.empty()) infeasible += (infeasible.empty() ? "" : ", ") + c.label + " (" + c.infeasible + ")";
    std::cout << "\n" << io::benchmark_set_name(set.set) << " failures: Hybrid A*: "
              << failures_text(set.cases, &CaseRun::baseline)
              << "; multi-modal: " << failures_text(set.cases, &CaseRun::multimodal) << "\n";
    if (!infeasible.empty()) std::cout << io::benchmark_set_name(set.set) << " infeasible: " << infeasible << "\n";
    if (!per_case) continue;
    std::cout << "\n";
    const std::vector<std::string> h{"case", "HA* result", "ms", "length", "cost", "expansions", "stopped by",
                                     "MM result", "ms", "length", "cost", "switches", "expansions", "stopped by"};
    print_header(h);
    for (const CaseRun& c : set.cases) {
      std::vector<std::string> row{c.label};
      for (const Attempt* a : {&c.baseline, &c.multimodal}) {
        row.push_back(a->success ? "ok" : failure_text(*a));
        row.push_back(formatted("%.1f", a->time_ms));
        row.push_back(a->success ? formatted("%.2f", a->length) : "–");
        row.push_back(a->success ? formatted("%.2f", a->cost) : "–");
        if (a == &c.multimodal) row.push_back(a->success ? std::to_string(a->switches) : "–");
        row.push_back(std::to_string(a->expansions));
        row.push_back(a->stopped_by);
      }
      print_row(row);
    }
  }
  std::cout.flush();
}

json attempt_json(const Attempt& a) {
  return {{"success", a.success},   {"reason", a.reason},         {"check", a.check},
          {"time_ms", a.time_ms},   {"length", a.length},         {"cost", a.cost},
          {"switches", a.switches}, {"expansions", a.expansions}, {"stopped_by", a.stopped_by},
          {"time_limited", a.time_limited}};
}

json planner_summary_json(const PlannerSummary& p) {
  return {{"successes", p.successes}, {"median_ms", p.median_ms}, {"max_ms", p.max_ms},
          {"median_length", p.median_length}, {"median_switches", p.median_switches}};
}

void print_json(const std::vector<SetRun>& sets, const BenchSettings& settings) {
  json out = {{"time_limit_ms", settings.time_limit_ms},
              {"max_expansions", expansion_budget(sets, settings) ? json(*expansion_budget(sets, settings)) : json(nullptr)},
              {"sets", json::array()}};
  for (const SetRun& set : sets) {
    const SetSummary s = summarise(set);
    json cases = json::array(), time_limited = json::array();
    for (const CaseRun& c : set.cases)
      for (const auto& [a, planner] : {std::pair{&c.baseline, "baseline"}, std::pair{&c.multimodal, "multimodal"}})
        if (a->time_limited) time_limited.push_back({{"case", c.label}, {"planner", planner}});
    for (const CaseRun& c : set.cases)
      cases.push_back({{"case", c.label}, {"file", c.file}, {"scenario", c.name}, {"robot", c.robot},
                       {"infeasible", c.infeasible.empty() ? json(nullptr) : json(c.infeasible)},
                       {"scale", c.scale}, {"baseline", attempt_json(c.baseline)},
                       {"multimodal", attempt_json(c.multimodal)}});
    out["sets"].push_back({{"set", std::string(io::benchmark_set_name(set.set))},
                           {"cases", cases},
                           {"feasible", s.feasible},
                           {"baseline", planner_summary_json(s.baseline)},
                           {"multimodal", planner_summary_json(s.multimodal)},
                           {"both_solved", s.both},
                           {"median_cost_ratio", s.median_cost_ratio},
                           {"max_cost_ratio", s.max_cost_ratio},
                           {"multimodal_fails_where_baseline_succeeds", s.regressions},
                           {"time_limited", time_limited}});
  }
  std::cout << out.dump(2) << "\n";
  std::cout.flush();
}

// ---- Figures ---------------------------------------------------------------------------------------------------

/// The set's hardest cases, drawn: every case a planner failed, then the multi-modal plans that expanded the most
/// nodes (not the slowest: the choice is the same on every machine), `count` in all.
void write_figures(const SetRun& set, const std::string& dir, int count) {
  std::vector<const CaseRun*> order;
  for (const CaseRun& c : set.cases)
    if (c.infeasible.empty()) order.push_back(&c);
  auto hardness = [](const CaseRun* c) {
    const int failures = !c->baseline.success + !c->multimodal.success;
    return std::make_pair(failures, c->multimodal.expansions);
  };
  std::stable_sort(order.begin(), order.end(), [&](auto* a, auto* b) { return hardness(a) > hardness(b); });
  fs::create_directories(dir);
  for (int i = 0; i < count && i < static_cast<int>(order.size()); ++i) {
    const CaseRun& c = *order[i];
    std::string name = std::string(io::benchmark_set_name(set.set)) + "-" + c.label;
    for (const std::string from : {" #", " ", "#"})  // "Berlin_0_256 #3" → "Berlin_0_256-3"
      for (std::size_t at; (at = name.find(from)) != std::string::npos;) name.replace(at, from.size(), "-");
    const std::string path = (fs::path(dir) / (name + ".svg")).string();
    std::ofstream f(path, std::ios::binary);
    f << io::plan_svg(c.scenario, c.multimodal.result, &c.baseline.result);
    if (!f.flush()) throw UsageError("--figures: cannot write '" + path + "'");
    std::fprintf(stderr, "wrote %s\n", path.c_str());
  }
}

// ---- Scale sweep -----------------------------------------------------------------------------------------------

struct SweepRow {
  std::string label;
  std::optional<double> baseline, multimodal;  ///< the smallest scale solved before the first failure
  std::string baseline_failure, multimodal_failure;  ///< the reason at the first failure ("" when none)
};

/// Scales from `from` down in steps of `step` while either planner still succeeds at the previous scale.
SweepRow sweep_world(const io::BenchmarkCase& c, const BenchSettings& settings, double from, double step, double to) {
  SweepRow row;
  row.label = c.label;
  bool baseline_alive = true, multimodal_alive = true;
  for (int k = 0;; ++k) {
    const double scale = std::round((from - k * step) * 1e6) / 1e6;
    if (scale < to - 1e-9 || !(baseline_alive || multimodal_alive)) break;
    io::ImportOptions o;
    o.robot = io::ImportRobot::quadsteer;
    o.scale = scale;
    const Scenario s = prepared(io::BenchmarkSet::barn, c, o, settings).scenario;
    const World world(s.map, s.robot);
    if (baseline_alive) {
      const Attempt a = attempt(baseline_scenario(s), world);
      if (a.success) row.baseline = scale;
      else baseline_alive = false, row.baseline_failure = formatted("%.2f", scale) + ": " + failure_text(a);
    }
    if (multimodal_alive) {
      const Attempt a = attempt(s, world);
      if (a.success) row.multimodal = scale;
      else multimodal_alive = false, row.multimodal_failure = formatted("%.2f", scale) + ": " + failure_text(a);
    }
    std::fprintf(stderr, "%s scale %.2f: baseline %s, multi-modal %s\n", c.label.c_str(), scale,
                 baseline_alive ? "ok" : "stopped", multimodal_alive ? "ok" : "stopped");
  }
  return row;
}

std::string scale_text(const std::optional<double>& s) { return s ? formatted("%.2f", *s) : "none"; }
/// A median of scales can fall between two steps (0.725): three decimals.
std::string median_text(double s) { return std::isfinite(s) ? formatted("%.3f", s) : "none"; }

/// Medians over the worlds, a world no scale solved counting as above every scale (as +inf).
double median_scale(const std::vector<SweepRow>& rows, std::optional<double> SweepRow::*which) {
  std::vector<double> v;
  for (const SweepRow& r : rows) v.push_back(r.*which ? *(r.*which) : std::numeric_limits<double>::infinity());
  return median(v);
}

std::string sweep_svg(const std::vector<SweepRow>& rows, double from, double step, double to) {
  const double w = 760, h = 420, left = 60, right = 20, top = 40, bottom = 130;
  const double plot_w = w - left - right, plot_h = h - top - bottom;
  const double lo = std::floor(to * 10) / 10, hi = std::ceil(from * 10) / 10;
  auto x = [&](std::size_t i) { return left + plot_w * (i + 0.5) / rows.size(); };
  auto y = [&](double s) { return top + plot_h * (hi - s) / (hi - lo); };
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + formatted("%.0f", w) + "\" height=\"" +
                    formatted("%.0f", h) + "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += "<text x=\"" + formatted("%.0f", w / 2) +
         "\" y=\"20\" text-anchor=\"middle\" font-size=\"14\">BARN: the smallest scene "
         "scale each planner still solves (lower is better)</text>\n";
  for (double s = lo; s <= hi + 1e-9; s += 0.1) {
    svg += "<line x1=\"" + formatted("%.1f", left) + "\" x2=\"" + formatted("%.1f", left + plot_w) + "\" y1=\"" + formatted("%.1f", y(s)) +
           "\" y2=\"" + formatted("%.1f", y(s)) + "\" stroke=\"#ddd\"/>\n";
    svg += "<text x=\"" + formatted("%.1f", left - 6) + "\" y=\"" + formatted("%.1f", y(s) + 4) +
           "\" text-anchor=\"end\">" + formatted("%.1f", s) + "</text>\n";
  }
  svg += "<text transform=\"translate(16," + formatted("%.0f", top + plot_h / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">scale (1 = BARN as published)</text>\n";
  const double unsolved_y = top - 8;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    svg += "<text transform=\"translate(" + formatted("%.1f", x(i) + 4) + "," + formatted("%.1f", top + plot_h + 14) +
           ") rotate(-50)\" text-anchor=\"end\">" + rows[i].label + "</text>\n";
    const auto mark = [&](const std::optional<double>& s, double dx, const char* colour, bool circle) {
      const double cy = s ? y(*s) : unsolved_y;
      const std::string cx = formatted("%.1f", x(i) + dx);
      if (circle)
        svg += "<circle cx=\"" + cx + "\" cy=\"" + formatted("%.1f", cy) + "\" r=\"5\" fill=\"" + colour + "\"/>\n";
      else
        svg += "<rect x=\"" + formatted("%.1f", x(i) + dx - 4.5) + "\" y=\"" + formatted("%.1f", cy - 4.5) +
               "\" width=\"9\" height=\"9\" fill=\"" + colour + "\"/>\n";
    };
    mark(rows[i].baseline, -5, "#7f7f7f", false);
    mark(rows[i].multimodal, 5, "#d62728", true);
  }
  const double ly = h - 30;
  svg += "<rect x=\"" + formatted("%.0f", left) + "\" y=\"" + formatted("%.0f", ly - 9) + "\" width=\"9\" height=\"9\" fill=\"#7f7f7f\"/>"
         "<text x=\"" + formatted("%.0f", left + 14) + "\" y=\"" + formatted("%.0f", ly) +
         "\">Hybrid A* (ackermann), median " + median_text(median_scale(rows, &SweepRow::baseline)) + "</text>\n";
  svg += "<circle cx=\"" + formatted("%.0f", left + 304) + "\" cy=\"" + formatted("%.0f", ly - 4.5) + "\" r=\"5\" fill=\"#d62728\"/>"
         "<text x=\"" + formatted("%.0f", left + 314) + "\" y=\"" + formatted("%.0f", ly) + "\">multi-modal, median " +
         median_text(median_scale(rows, &SweepRow::multimodal)) + "</text>\n";
  svg += "<text x=\"" + formatted("%.0f", left) + "\" y=\"" + formatted("%.0f", ly + 20) + "\" fill=\"#555\">From " + formatted("%.2f", from) + " down by " + formatted("%.2f", step) +
         ", each planner until its first failure; on the " + formatted("%.2f", to) + " line: solved at every scale tried." + "</text>\n</svg>\n";
  return svg;
}

int run_scale_sweep(const Args& args, const BenchSettings& settings) {
  const double from = args.number("from").value_or(1.2), step = args.number("step").value_or(0.05),
               to = args.number("to").value_or(0.3);
  if (!(step > 0 && step <= 1 && to > 0 && from >= to && from <= 10))
    throw UsageError("--from, --step, --to: need 0 < --to ≤ --from ≤ 10 and 0 < --step ≤ 1");
  const std::string dir = args.value("dir").value_or("benchmarks/external/barn");
  std::vector<SweepRow> rows;
  for (const io::BenchmarkCase& c : io::benchmark_cases(io::BenchmarkSet::barn, dir))
    rows.push_back(sweep_world(c, settings, from, step, to));
  if (args.flag("json")) {
    json out = json::array();
    for (const SweepRow& r : rows)
      out.push_back({{"world", r.label},
                     {"baseline", r.baseline ? json(*r.baseline) : json(nullptr)},
                     {"multimodal", r.multimodal ? json(*r.multimodal) : json(nullptr)},
                     {"baseline_failure", r.baseline_failure},
                     {"multimodal_failure", r.multimodal_failure}});
    std::cout << json{{"from", from}, {"step", step}, {"to", to}, {"worlds", out}}.dump(2) << "\n";
  } else {
    print_header({"world", "Hybrid A* smallest scale", "its first failure", "multi-modal smallest scale",
                  "its first failure"});
    for (const SweepRow& r : rows)
      print_row({r.label, scale_text(r.baseline), r.baseline_failure.empty() ? "–" : r.baseline_failure,
                 scale_text(r.multimodal), r.multimodal_failure.empty() ? "–" : r.multimodal_failure});
    print_row({"**median**", median_text(median_scale(rows, &SweepRow::baseline)), "",
               median_text(median_scale(rows, &SweepRow::multimodal)), ""});
    std::cout << "\nScales from " << formatted("%.2f", from) << " down in steps of " << formatted("%.2f", step)
              << " (not below " << formatted("%.2f", to) << "); each planner stops at its first failure. \"none\": not solved at "
              << formatted("%.2f", from) << " (counted as above every scale in the median).\n";
  }
  if (const auto svg = args.value("svg")) {
    std::ofstream f(*svg, std::ios::binary);
    if (!f || !(f << sweep_svg(rows, from, step, to)) || !f.flush()) throw UsageError("--svg: cannot write '" + *svg + "'");
  }
  std::cout.flush();
  return kExitOk;
}

int run_bench_external(const Args& args) {
  const std::string& name = args.positional.at(0);
  BenchSettings settings;
  settings.args = &args;
  settings.time_limit_ms = args.number("time-limit-ms").value_or(kDefaultTimeLimitMs);
  if (!(settings.time_limit_ms >= 1 && settings.time_limit_ms <= 1e7))
    throw UsageError("--time-limit-ms: must be from 1 to 10000000");
  settings.max_expansions = args.integer("max-expansions");
  if (settings.max_expansions && (*settings.max_expansions < 1 || *settings.max_expansions > 10000000))
    throw UsageError("--max-expansions: must be from 1 to 10000000");
  if (args.flag("scale-sweep")) {
    if (name != "barn") throw UsageError("--scale-sweep runs on the barn set");
    return run_scale_sweep(args, settings);
  }
  std::vector<io::BenchmarkSet> sets;
  if (name == "all")
    sets = {io::BenchmarkSet::tpcap, io::BenchmarkSet::benchmr, io::BenchmarkSet::barn, io::BenchmarkSet::movingai};
  else if (!io::benchmark_set_from_name(name))
    throw UsageError("unknown benchmark set '" + name + "' (tpcap, benchmr, barn, movingai or all)");
  else
    sets = {benchmark_set_argument(name)};
  if (args.value("dir") && sets.size() > 1) throw UsageError("--dir names one set's folder: give one set, not all");
  const int queries = args.integer("queries").value_or(20);
  if (queries < 1 || queries > 100000) throw UsageError("--queries: must be from 1 to 100000");
  const io::ImportOptions options = import_options(args);
  if (options.index) throw UsageError("--index picks one query for `import`; bench-external runs --queries per map");

  // Every case is imported before any planning, and planned as imported: a bad file stops the bench at once.
  struct SetWork {
    io::BenchmarkSet set;
    std::vector<io::BenchmarkCase> cases;
    std::vector<io::ImportedScenario> imported;
  };
  std::vector<SetWork> work;
  for (const io::BenchmarkSet set : sets) {
    const std::string dir = args.value("dir").value_or("benchmarks/external/" + std::string(io::benchmark_set_name(set)));
    SetWork w{set, io::benchmark_cases(set, dir, queries), {}};
    for (const io::BenchmarkCase& c : w.cases) w.imported.push_back(prepared(set, c, options, settings));
    work.push_back(std::move(w));
  }
  std::vector<SetRun> runs;
  for (const SetWork& w : work) {
    SetRun run{w.set, {}};
    for (std::size_t i = 0; i < w.cases.size(); ++i)
      run.cases.push_back(run_case(w.set, w.cases[i], w.imported[i], i + 1, w.cases.size()));
    if (const auto dir = args.value("figures")) write_figures(run, *dir, args.integer("figure-count").value_or(3));
    runs.push_back(std::move(run));
  }
  if (args.flag("json")) print_json(runs, settings);
  else print_markdown(runs, args.flag("cases"), settings);
  return kExitOk;
}

}  // namespace

Command bench_external_command() {
  return {{"bench-external",
           "quadsteer bench-external tpcap|benchmr|barn|movingai|all [--dir D] [--robot R] [--scale S] "
           "[--modes LIST] [--max-expansions N] [--time-limit-ms T] [--queries N] [--cases] [--json] [--figures DIR] | "
           "barn --scale-sweep [--from A --step B --to C] [--svg F]",
           "Run a public benchmark set (docs/benchmarks.md): every case imported as `quadsteer import` does,\n"
           "planned by the Ackermann-only baseline and the multi-modal planner on an expansion budget\n"
           "(--max-expansions per search; the clock, --time-limit-ms, is only a generous safety net, and every\n"
           "plan it stops is named), every path checked independently of the planner: every figure but the\n"
           "times is the same on any machine. Prints success, median and max planning time, median length,\n"
           "the multi-modal/baseline cost ratio and switches per set (Markdown, or JSON), with a progress\n"
           "line per case on stderr. --scale-sweep (barn): per world, the smallest scene scale at\n"
           "which each planner still finds a path. Exit 0 when the bench ran, 2 on bad input.",
           {{"dir", "D", "the set's folder (default benchmarks/external/SET)"},
            {"robot", "benchmark|quadsteer", "as for `quadsteer import` (default: each set's)"},
            {"scale", "S", "as for `quadsteer import` (default: each set's)"},
            {"raster", "M", "as for `quadsteer import` (default: the robot's width / 25)"},
            {"modes", "LIST", "the multi-modal planner's modes, e.g. ackermann,lateral,parallel,spin"},
            {"heuristic", "NAME", "planner.heuristic for both planners"},
            {"mode-selection", "all|heuristic", "planner.mode_selection"},
            {"max-expansions", "N", "planner.max_expansions for both planners (default: the scenario's, 200000)"},
            {"time-limit-ms", "T", "wall-clock limit per plan (default 120000); a plan it stops is named in the output"},
            {"queries", "N", "MovingAI: the first N queries of every .scen file (default 20)"},
            {"cases", "", "also print a table of every case"},
            {"json", "", "print JSON instead of Markdown"},
            {"figures", "DIR", "draw each set's hardest cases (failures first, then the most expansions) as SVG in DIR"},
            {"figure-count", "N", "how many figures per set (default 3)"},
            {"scale-sweep", "", "barn only: the smallest scale each planner solves, per world"},
            {"from", "A", "scale sweep: the first scale (default 1.2)"},
            {"step", "B", "scale sweep: the step (default 0.05)"},
            {"to", "C", "scale sweep: the smallest scale tried (default 0.3)"},
            {"svg", "F", "scale sweep: write the figure here"}},
           1,
           1},
          run_bench_external};
}

}  // namespace quadsteer::cli
