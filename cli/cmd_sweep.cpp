// quadsteer sweep: random problems nobody tuned for (core/random_problems.hpp), each planned by the
// Ackermann-only baseline and the multi-modal planner (and, with --reference, the admissible heuristic with a
// large budget), every path checked independently of the planner, and the comparison summarised.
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
#include "quadsteer/io/scenario_json.hpp"
#include "quadsteer/plan/planner.hpp"
#include "quadsteer/tools/independent_check.hpp"
#include "quadsteer/tools/random_problems.hpp"
#include "quadsteer/tracking/tracker.hpp"
#include "quadsteer/world/obstacle.hpp"
#include "quadsteer/world/world.hpp"

namespace quadsteer::cli {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

/// A planner's run on one problem, with what the independent check found.
struct Outcome {
  bool success = false;
  std::string reason;
  double cost = 0.0, length = 0.0, time_ms = 0.0;
  double drive_time = 0.0;  ///< the path's driving time (PathMetrics::drive_time) [s]
  double value = 0.0;       ///< what the planner minimised: the cost, or under the time objective drive_time
  int expansions = 0, switches = 0;
  double first_cost = 0.0;
  int first_expansions = 0;
  bool converged = false;
  PathSource source = PathSource::search;
  std::string stopped_by;
  std::optional<double> refined_from;  ///< the searched path's cost, when refinement lowered it
  std::string check;  ///< what the independent check found wrong; empty when the path passed
  double clearance = 0.0;          ///< the clearance the plan keeps by construction (PlanResult::clearance) [m]
  double trajectory_clearance = 0.0;  ///< its trajectory's minimum clearance [m]
  std::optional<tracking::TrackingMetrics> tracked;  ///< with --track: the simulated robot driving the trajectory
};

struct Problem {
  int index = 0;
  std::string kind, name;
  Outcome baseline, multimodal;
  std::optional<Outcome> reference;
  /// Under the time objective: the multi-modal planner under the cost objective, for the time its path drives in.
  std::optional<Outcome> cost_plan;
};

/// Plans `s` in planners of its own (every run starts as cold as the others, so their times compare), as
/// plan_scenario does (with planner.clearance in the grown world, and where no path keeps it in the true one), checks
/// the path independently of the planner, and with `track` drives its trajectory with the simulated robot.
Outcome run(const Scenario& s, const tracking::TrackingOptions* track = nullptr) {
  const ScenarioPlanner planners(s);
  std::optional<trajectory::TrajectoryOptions> trajectory;
  if (s.trajectory.enabled) trajectory = s.trajectory;
  const PlanResult r = planners.plan(plan_request(s), Clock::now(), trajectory);
  Outcome o;
  o.success = r.success;
  o.reason = std::string(reason_name(r.reason));
  o.time_ms = r.time_ms;
  o.expansions = r.expansions;
  o.converged = r.converged();
  o.stopped_by = std::string(stop_name(r.stopped_by()));
  if (r.reason == FailureReason::invalid_path) o.check = "the planner's own check: " + r.message;
  if (!r.success) return o;
  o.cost = r.path.metrics.cost;
  o.drive_time = r.path.metrics.drive_time;
  o.value = planners.planner().objective_value(r.path);
  o.length = r.path.metrics.length;
  o.switches = r.path.metrics.switches;
  o.first_cost = r.first_cost;
  o.first_expansions = r.first_expansions;
  o.source = r.source;
  o.clearance = r.clearance;
  if (s.planner.objective == Objective::time) {
    if (r.refinement.drive_time_after < r.refinement.drive_time_before) o.refined_from = r.refinement.drive_time_before;
  } else if (r.refinement.cost_after < r.refinement.cost_before) {
    o.refined_from = r.refinement.cost_before;
  }
  o.check = tools::independent_check(s, r.path);
  if (!r.trajectory) return o;
  o.trajectory_clearance = r.trajectory->metrics.min_clearance;
  if (o.check.empty()) o.check = tools::independent_trajectory_check(s, r.path, *r.trajectory);
  if (track) o.tracked = tracking::track(*r.trajectory, planners.world(), *track).metrics;
  return o;
}

// ---- statistics -----------------------------------------------------------------------------------

/// The q-quantile (0 … 1) by linear interpolation between order statistics; 0 for no values.
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(at)), hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (at - static_cast<double>(lo));
}

struct Summary {
  int problems = 0, baseline_ok = 0, multimodal_ok = 0, both = 0, costlier = 0, check_failures = 0;
  int from_single_mode = 0, reference_ok = 0, reference_converged = 0, refined = 0;
  int cost_plans = 0, slower_than_cost_plan = 0;  ///< under the time objective
  std::vector<double> reduction, time_ratio, reference_excess, first_excess, refinement_gain;
  std::vector<double> change_vs_cost_plan, planning_vs_cost_plan;
  int tracked = 0, tracked_ok = 0, kept_clearance = 0;  ///< with --track; plans that kept planner.clearance
  std::vector<double> tracked_lateral, tracked_longitudinal, tracked_goal;
};

Summary summarise(const std::vector<Problem>& problems, const std::string& kind) {
  Summary s;
  for (const Problem& p : problems) {
    if (!kind.empty() && p.kind != kind) continue;
    ++s.problems;
    s.baseline_ok += p.baseline.success;
    s.multimodal_ok += p.multimodal.success;
    for (const Outcome* o : {&p.baseline, &p.multimodal})
      if (!o->check.empty()) ++s.check_failures;
    if (p.reference && !p.reference->check.empty()) ++s.check_failures;
    if (p.baseline.success && p.multimodal.success) {
      ++s.both;
      if (p.multimodal.value > p.baseline.value + 1e-9) ++s.costlier;
      s.reduction.push_back(1.0 - p.multimodal.value / p.baseline.value);
      s.time_ratio.push_back(p.multimodal.time_ms / std::max(p.baseline.time_ms, 1e-3));
    }
    if (p.multimodal.tracked) {
      const tracking::TrackingMetrics& m = *p.multimodal.tracked;
      ++s.tracked;
      s.tracked_ok += m.success;
      s.tracked_lateral.push_back(m.overall.mean_lateral);
      s.tracked_longitudinal.push_back(m.overall.mean_longitudinal);
      s.tracked_goal.push_back(m.goal_position_error);
    }
    if (p.multimodal.success) {
      s.kept_clearance += p.multimodal.clearance > 0;
      s.from_single_mode += p.multimodal.source == PathSource::single_mode;
      s.refined += p.multimodal.refined_from.has_value();
      s.refinement_gain.push_back(p.multimodal.refined_from ? 1.0 - p.multimodal.value / *p.multimodal.refined_from : 0.0);
      s.first_excess.push_back(p.multimodal.first_cost / p.multimodal.value - 1.0);
    }
    if (p.cost_plan && p.cost_plan->success && p.multimodal.success) {
      ++s.cost_plans;
      s.slower_than_cost_plan += p.multimodal.drive_time > p.cost_plan->drive_time + 1e-9;
      s.change_vs_cost_plan.push_back(p.multimodal.drive_time / p.cost_plan->drive_time - 1.0);
      s.planning_vs_cost_plan.push_back(p.multimodal.time_ms / std::max(p.cost_plan->time_ms, 1e-3));
    }
    if (p.reference) {
      s.reference_ok += p.reference->success;
      s.reference_converged += p.reference->success && p.reference->converged;
      if (p.reference->success && p.reference->converged && p.multimodal.success)
        s.reference_excess.push_back(p.multimodal.value / p.reference->value - 1.0);
    }
  }
  return s;
}

std::string percent(double v) {
  if (std::abs(v) < 0.0005) return "0.0 %";  // not "-0.0 %"
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.1f %%", 100.0 * v);
  return buf;
}

std::string ratio(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

void print_markdown(const std::vector<Problem>& problems, bool with_reference, bool for_time, std::uint64_t seed) {
  std::cout << (for_time ? "| problems | kind | baseline ok | multi-modal ok | multi-modal slower | median drive-time change "
                         : "| problems | kind | baseline ok | multi-modal ok | multi-modal costlier | median cost change ")
            << "| p10 / p90 | median time ratio | p90 time ratio | Ackermann path kept | refined (median / p90 change) "
               "| failed checks |";
  if (with_reference) std::cout << " reference converged | multi-modal vs reference (median / p90) |";
  if (for_time) std::cout << " slower than the cost objective's plan | drive time vs it (median / p10) | planning time vs it (median) |";
  std::cout << "\n|---:|:---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|";
  if (with_reference) std::cout << "---:|---:|";
  if (for_time) std::cout << "---:|---:|---:|";
  std::cout << "\n";
  for (const std::string& kind : {std::string(), std::string("parking"), std::string("field"),
                                  std::string("corridor"), std::string("maze")}) {
    const Summary s = summarise(problems, kind);
    if (s.problems == 0) continue;
    std::cout << "| " << s.problems << " | " << (kind.empty() ? "all" : kind) << " | " << s.baseline_ok << " | "
              << s.multimodal_ok << " | " << s.costlier << " of " << s.both << " | " << percent(-quantile(s.reduction, 0.5))
              << " | " << percent(-quantile(s.reduction, 0.9)) << " / " << percent(-quantile(s.reduction, 0.1)) << " | "
              << ratio(quantile(s.time_ratio, 0.5)) << " | " << ratio(quantile(s.time_ratio, 0.9)) << " | "
              << s.from_single_mode << " | " << s.refined << " (" << percent(-quantile(s.refinement_gain, 0.5)) << " / "
              << percent(-quantile(s.refinement_gain, 0.9)) << ") | " << s.check_failures << " |";
    if (with_reference)
      std::cout << " " << s.reference_converged << " of " << s.problems << " | "
                << percent(quantile(s.reference_excess, 0.5)) << " / " << percent(quantile(s.reference_excess, 0.9))
                << " |";
    if (for_time)
      std::cout << " " << s.slower_than_cost_plan << " of " << s.cost_plans << " | "
                << percent(quantile(s.change_vs_cost_plan, 0.5)) << " / " << percent(quantile(s.change_vs_cost_plan, 0.1))
                << " | " << ratio(quantile(s.planning_vs_cost_plan, 0.5)) << " |";
    std::cout << "\n";
  }
  std::cout << "\nSeed " << seed
            << (for_time ? ". Objective: driving time (PathMetrics::drive_time, the raw path's), for both planners. Drive-time "
                           "change: multi-modal / baseline − 1 (negative: faster). The cost objective's plan: the multi-modal "
                           "planner under the paper's cost on the same problem; its path's driving time, and plan() time. "
                         : "")
            << ". Cost change: multi-modal cost / baseline cost − 1 over the problems both solve (negative: cheaper). "
               "Time ratio: multi-modal plan() time / baseline plan() time, planned one after the other. Ackermann path kept: "
               "multi-modal plans whose single-mode search found the cheaper path. Refined: multi-modal plans whose "
               "refinement lowered the cost, and the cost change it made over all of them. Failed checks: paths that a check "
               "independent of the planner rejects (start, exact goal, exact obstacle geometry, spacing, cost terms; and the "
               "trajectory's limits, rest at cusps and switches, and exact geometry).\n";
}

std::string centimetres(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f cm", 100.0 * metres);
  return buf;
}

/// With --track: the tracking table by kind, then every failed run with why and how close its plan came to an obstacle.
void print_tracking_markdown(const std::vector<Problem>& problems, const tracking::TrackingOptions& options) {
  std::cout << "\n| tracked | kind | success | median mean lateral | median mean longitudinal | median goal error | kept "
               "planner.clearance |\n|---:|:---|---:|---:|---:|---:|---:|\n";
  for (const std::string& kind : {std::string(), std::string("parking"), std::string("field"),
                                  std::string("corridor"), std::string("maze")}) {
    const Summary s = summarise(problems, kind);
    if (s.tracked == 0) continue;
    char rate[32];
    std::snprintf(rate, sizeof rate, "%d (%.1f %%)", s.tracked_ok, 100.0 * s.tracked_ok / s.tracked);
    std::cout << "| " << s.tracked << " | " << (kind.empty() ? "all" : kind) << " | " << rate << " | "
              << centimetres(quantile(s.tracked_lateral, 0.5)) << " | " << centimetres(quantile(s.tracked_longitudinal, 0.5))
              << " | " << centimetres(quantile(s.tracked_goal, 0.5)) << " | " << s.kept_clearance << " |\n";
  }
  std::cout << "\nTracking: the multi-modal plans' trajectories driven by the simulated robot (docs/tracking.md), noise "
            << tracking::noise_name(options.noise) << ", seed " << options.seed
            << ". Success: no collision, at rest within settle_time of the planned end, and within "
            << centimetres(options.goal_tolerance) << " of the goal. Errors: means over every control step.\n";
  bool header = false;
  for (const Problem& p : problems) {
    if (!p.multimodal.tracked || p.multimodal.tracked->success) continue;
    if (!header) std::cout << "\nFailed runs:\n";
    header = true;
    const tracking::TrackingMetrics& m = *p.multimodal.tracked;
    std::cout << "- " << p.name << ": " << tracking_failure(m, options) << "; the plan's trajectory passes "
              << centimetres(p.multimodal.trajectory_clearance) << " from an obstacle, the robot strayed up to "
              << centimetres(m.overall.max_lateral) << " sideways and " << centimetres(m.overall.max_longitudinal)
              << " along it\n";
  }
}

json tracking_json(const tracking::TrackingMetrics& m) {
  return {{"success", m.success}, {"collision", m.collision}, {"settled", m.settled},
          {"mean_lateral", m.overall.mean_lateral}, {"max_lateral", m.overall.max_lateral},
          {"mean_longitudinal", m.overall.mean_longitudinal}, {"max_longitudinal", m.overall.max_longitudinal},
          {"goal_position_error", m.goal_position_error}, {"min_clearance", m.min_clearance},
          {"completion_time", m.completion_time}, {"planned_time", m.planned_time}};
}

json outcome_json(const Outcome& o) {
  json j = {{"success", o.success}, {"reason", o.reason}, {"time_ms", o.time_ms}, {"expansions", o.expansions},
            {"stopped_by", o.stopped_by}, {"converged", o.converged}};
  if (o.success) {
    j.update({{"cost", o.cost}, {"drive_time", o.drive_time}, {"length", o.length}, {"switches", o.switches}, {"first_cost", o.first_cost},
              {"first_expansions", o.first_expansions}, {"produced_by", source_name(o.source)},
              {"check", o.check.empty() ? "passed" : o.check}});
    if (o.refined_from) j["refined_from"] = *o.refined_from;
    j["clearance"] = o.clearance;
    j["trajectory_clearance"] = o.trajectory_clearance;
    if (o.tracked) j["tracking"] = tracking_json(*o.tracked);
  }
  return j;
}

void print_json(const std::vector<Problem>& problems, std::uint64_t seed) {
  json out = {{"seed", seed}, {"problems", json::array()}};
  for (const Problem& p : problems) {
    json j = {{"index", p.index}, {"kind", p.kind}, {"name", p.name}, {"baseline", outcome_json(p.baseline)},
              {"multimodal", outcome_json(p.multimodal)}};
    if (p.reference) j["reference"] = outcome_json(*p.reference);
    if (p.cost_plan) j["cost_objective"] = outcome_json(*p.cost_plan);
    out["problems"].push_back(j);
  }
  const Summary s = summarise(problems, "");
  out["summary"] = {{"problems", s.problems},
                    {"baseline_ok", s.baseline_ok},
                    {"multimodal_ok", s.multimodal_ok},
                    {"both", s.both},
                    {"costlier", s.costlier},
                    {"median_cost_change", -quantile(s.reduction, 0.5)},
                    {"median_time_ratio", quantile(s.time_ratio, 0.5)},
                    {"p90_time_ratio", quantile(s.time_ratio, 0.9)},
                    {"refined", s.refined},
                    {"median_refinement_change", -quantile(s.refinement_gain, 0.5)},
                    {"failed_checks", s.check_failures},
                    {"reference_converged", s.reference_converged},
                    {"median_reference_excess", quantile(s.reference_excess, 0.5)}};
  if (s.tracked > 0)
    out["summary"].update({{"tracked", s.tracked},
                           {"tracking_success", s.tracked_ok},
                           {"kept_clearance", s.kept_clearance},
                           {"median_tracked_mean_lateral", quantile(s.tracked_lateral, 0.5)},
                           {"median_tracked_mean_longitudinal", quantile(s.tracked_longitudinal, 0.5)},
                           {"median_tracked_goal_error", quantile(s.tracked_goal, 0.5)}});
  if (s.cost_plans > 0)
    out["summary"].update({{"slower_than_cost_objective", s.slower_than_cost_plan},
                           {"median_change_vs_cost_objective", quantile(s.change_vs_cost_plan, 0.5)},
                           {"median_planning_time_vs_cost_objective", quantile(s.planning_vs_cost_plan, 0.5)}});
  std::cout << out.dump(2) << "\n";
}

void progress(const Problem& p, int done, int count) {
  auto text = [](const Outcome& o) {
    char buf[96];
    if (o.success) std::snprintf(buf, sizeof buf, "%.2f (%.1f ms)", o.value, o.time_ms);
    else std::snprintf(buf, sizeof buf, "%s (%.1f ms)", o.reason.c_str(), o.time_ms);
    return std::string(buf);
  };
  std::cerr << "sweep " << done << "/" << count << " " << p.name << ": baseline " << text(p.baseline)
            << ", multi-modal " << text(p.multimodal);
  if (p.reference) std::cerr << ", reference " << text(*p.reference) << (p.reference->converged ? " converged" : "");
  if (p.cost_plan && p.cost_plan->success) std::cerr << ", cost objective's path " << p.cost_plan->drive_time << " s";
  for (const Outcome* o : {&p.baseline, &p.multimodal, p.reference ? &*p.reference : nullptr, p.cost_plan ? &*p.cost_plan : nullptr})
    if (o && !o->check.empty()) std::cerr << " CHECK FAILED: " << o->check;
  std::cerr << "\n";
}

/// The planner settings of every problem: the defaults, with --planner's JSON object of scenario "planner" keys
/// applied by the scenario reader's rules (a bad key or value is a usage error naming it).
PlannerConfig planner_from_option(const Args& args) {
  PlannerConfig planner;
  const auto text = args.value("planner");
  if (!text) return planner;
  nlohmann::json overrides;
  try {
    overrides = nlohmann::json::parse(*text);
  } catch (const nlohmann::json::parse_error& e) {
    throw UsageError(std::string("--planner: not JSON: ") + e.what());
  }
  if (!overrides.is_object()) throw UsageError("--planner: a JSON object of planner keys, e.g. '{\"improvement_ratio\": 1}'");
  // Unknown keys, which a scenario file only warns about, are refused here: a misspelt setting would leave the
  // sweep planning with the default unnoticed.
  std::vector<InputIssue> issues;
  try {
    io::apply_planner_overrides(planner, overrides, "", issues, "planner");
  } catch (const InputError& e) {
    issues = e.issues();
  }
  if (issues.empty()) return planner;
  std::string text_of_issues;
  for (InputIssue issue : issues) {
    const std::string ignored = " (ignored)";  // the reader's wording for a file, where it only warns
    if (const auto at = issue.message.find(ignored); at != std::string::npos) issue.message.erase(at, ignored.size());
    text_of_issues += (text_of_issues.empty() ? "" : "; ") + issue.to_string();
  }
  throw UsageError("--planner: " + text_of_issues);
}

int run_sweep(const Args& args) {
  const auto seed_value = args.integer("seed").value_or(1);
  if (seed_value < 0) throw UsageError("--seed: must be ≥ 0");
  const auto seed = static_cast<std::uint64_t>(seed_value);
  const int count = args.integer("count").value_or(200);
  const int first = args.integer("first").value_or(0);
  if (count < 1 || first < 0) throw UsageError("--count must be ≥ 1 and --first ≥ 0");
  const bool with_reference = args.flag("reference");
  const int reference_expansions = args.integer("reference-expansions").value_or(4000000);
  const double reference_time_ms = args.number("reference-time-limit-ms").value_or(300000.0);
  if (reference_expansions < 1 || !(reference_time_ms > 0))
    throw UsageError("--reference-expansions and --reference-time-limit-ms must be positive");
  const auto write_dir = args.value("write");
  const bool plan = !args.flag("no-plan");
  if (!plan && !write_dir) throw UsageError("--no-plan: only with --write DIR (there is nothing else to do)");
  if (write_dir) {
    std::error_code ec;
    fs::create_directories(*write_dir, ec);
    if (ec) throw UsageError("--write: cannot create '" + *write_dir + "': " + ec.message());
  }

  const bool track = args.flag("track");
  tracking::TrackingOptions track_options;
  if (const auto noise = args.value("noise")) {
    const auto level = tracking::noise_from_name(*noise);
    if (!level) throw UsageError("--noise: must be none, default or high, got '" + *noise + "'");
    track_options.noise = *level;
  }
  const auto track_seed = args.integer("track-seed").value_or(1);
  if (track_seed < 0) throw UsageError("--track-seed: must be ≥ 0");
  track_options.seed = static_cast<std::uint64_t>(track_seed);
  if (!track && (args.value("noise") || args.value("track-seed")))
    throw UsageError("--noise and --track-seed: only with --track");
  const PlannerConfig planner = planner_from_option(args);
  std::vector<Problem> problems;
  for (int i = first; i < first + count; ++i) {
    const Scenario multimodal = random_problem(seed, i, RobotParams{}, planner);
    Problem p;
    p.index = i;
    p.kind = std::string(kind_name(problem_kind(i)));
    p.name = multimodal.name;
    if (write_dir) {
      std::ofstream file(fs::path(*write_dir) / (multimodal.name + ".json"));
      file << io::scenario_to_json(multimodal).dump(2) << "\n";
      if (!file) throw UsageError("--write: cannot write into '" + *write_dir + "'");
    }
    if (!plan) continue;
    p.baseline = run(baseline_scenario(multimodal));
    p.multimodal = run(multimodal, track ? &track_options : nullptr);
    if (with_reference) {
      Scenario reference = multimodal;
      reference.planner.heuristic = HeuristicKind::admissible;
      reference.planner.max_expansions = reference_expansions;
      reference.planner.time_limit_ms = reference_time_ms;
      reference.planner.improvement_ratio = 1e9;  // no improvement budget: run until it converges
      reference.planner.improvement_min_expansions = reference_expansions;
      // One search over every mode: converged, it has proved its bound over the Ackermann-only paths too, so a
      // second, single-mode search would only halve its budget.
      reference.planner.single_mode_search = false;
      p.reference = run(reference);
    }
    if (planner.objective == Objective::time) {
      Scenario for_cost = multimodal;
      for_cost.planner.objective = Objective::cost;
      p.cost_plan = run(for_cost);
    }
    progress(p, i - first + 1, count);
    problems.push_back(std::move(p));
  }
  if (!plan) {
    std::cerr << "wrote " << count << (count == 1 ? " problem" : " problems") << " into " << *write_dir << "\n";
    return kExitOk;
  }
  if (args.flag("json")) print_json(problems, seed);
  else print_markdown(problems, with_reference, planner.objective == Objective::time, seed);
  if (track && !args.flag("json")) print_tracking_markdown(problems, track_options);
  const Summary s = summarise(problems, "");
  return s.check_failures == 0 ? kExitOk : kExitInternal;
}

}  // namespace

Command sweep_command() {
  return {{"sweep",
           "quadsteer sweep [--seed S] [--count N] [--first K] [--reference [--reference-expansions N] "
           "[--reference-time-limit-ms T]] [--planner JSON] [--track [--noise none|default|high] [--track-seed N]] [--json] "
           "[--write DIR [--no-plan]]",
           "Plan random problems with the baseline and the multi-modal planner and compare them.\n"
           "Problems come from the built-in generator (parking lots, obstacle fields, corridors, mazes; 10–40 m;\n"
           "default robot and settings): problem K of seed S is the same on every machine. Each path is checked\n"
           "independently of the planner (start, exact goal, exact obstacle geometry, spacing, cost terms); a\n"
           "progress line per problem goes to stderr, then a Markdown table (or JSON) to stdout. --reference also\n"
           "plans with the admissible heuristic and a large budget, the reference optimum. --track drives every\n"
           "multi-modal trajectory with the simulated robot (docs/tracking.md) and lists the failed runs. Exit 0 when every\n"
           "path passed the check, 1 when one did not (or the planner's own check rejected one), 2 on bad usage.",
           {{"seed", "S", "the sweep's seed (default 1)"},
            {"count", "N", "how many problems (default 200)"},
            {"first", "K", "start at problem K (default 0)"},
            {"reference", "", "also plan with heuristic \"admissible\" and a large budget (slow)"},
            {"reference-expansions", "N", "the reference's max_expansions (default 4000000)"},
            {"reference-time-limit-ms", "T", "the reference's time_limit_ms (default 300000)"},
            {"planner", "JSON", "planner settings for every problem (both planners), as a scenario's \"planner\" object, e.g. '{\"improvement_ratio\": 1}'"},
            {"track", "", "drive each multi-modal trajectory with the simulated robot and report the tracking"},
            {"noise", "LEVEL", "with --track: the disturbances, none, default or high (default: default)"},
            {"track-seed", "N", "with --track: the disturbances' seed (default 1)"},
            {"json", "", "print every problem's results and the summary as JSON"},
            {"write", "DIR", "also write each problem as a scenario file into DIR"},
            {"no-plan", "", "with --write: only write the problems, plan nothing (for scripts/bench-vs-release.sh)"}},
           0,
           0},
          run_sweep};
}

}  // namespace quadsteer::cli
