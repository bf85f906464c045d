#include "quadsteer/plan/planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "quadsteer/common/limits.hpp"
#include "quadsteer/plan/path_check.hpp"
#include "quadsteer/search/search.hpp"

namespace quadsteer {

std::string_view reason_name(FailureReason reason) {
  switch (reason) {
    case FailureReason::none: return "none";
    case FailureReason::start_in_collision: return "start_in_collision";
    case FailureReason::goal_in_collision: return "goal_in_collision";
    case FailureReason::out_of_map: return "out_of_map";
    case FailureReason::no_path: return "no_path";
    case FailureReason::budget_exhausted: return "budget_exhausted";
    case FailureReason::invalid_path: return "invalid_path";
    case FailureReason::cancelled: return "cancelled";
  }
  return "unknown";
}

std::string_view source_name(PathSource source) {
  return source == PathSource::single_mode ? "single_mode" : "search";
}

StopCause PlanResult::stopped_by() const {
  if (search.stopped_by != StopCause::none || !single_mode) return search.stopped_by;
  return single_mode->stopped_by;
}

PlannerConfig planner_config(const Scenario& scenario) {
  PlannerConfig config = scenario.planner;
  config.drive_speed = scenario.trajectory.v_max;
  return config;
}

PlanRequest plan_request(const Scenario& s, bool record_trace) {
  return {s.start, s.start_mode, Goal{s.goal, s.goal_mode, s.goal_tolerance}, record_trace};
}

namespace {

/// How much farther refinement reaches for time than planner.refine_reach: on the first 60 problems of sweep seeds 2
/// and 3 the median saving against Ackermann-only grew from 9.1 % and 10.3 % at 1× to 11.3 % and 11.1 % at 2×, and no
/// further at 3×, for about 3 % more planning time (docs/planner.md, "Planning for time").
constexpr double kTimeRefineReachFactor = 2.0;

bool contains(const std::vector<Mode>& modes, Mode m) { return std::find(modes.begin(), modes.end(), m) != modes.end(); }

double milliseconds_since(Clock::time_point started) {
  return std::chrono::duration<double, std::milli>(Clock::now() - started).count();
}

/// The result of a plan whose time ran out in `phase`, before any search could report.
PlanResult out_of_time(const PlannerConfig& config, const TimeLimitReached& phase, Clock::time_point started) {
  PlanResult result;
  result.search.modes = config.modes;
  result.search.stopped_by = StopCause::time;
  result.reason = FailureReason::budget_exhausted;
  result.message = "time_limit_ms (" + std::to_string(static_cast<long long>(config.time_limit_ms)) +
                   " ms) reached while " + phase.what();
  result.time_ms = milliseconds_since(started);
  return result;
}

}  // namespace

GoalFootprint goal_footprint(const FootprintChecker& footprint, const Goal& goal) {
  // Every accepted heading, every 5° at most: the goal heading first, then the whole interval θ ± tolerance ends
  // included (not only its ends, which may both collide where a heading between them is free), or the full turn.
  constexpr double kStep = kTwoPi / 72;
  std::vector<double> headings{goal.pose.theta};
  const double half = goal.tolerance.any_heading ? kPi : std::min(goal.tolerance.heading, kPi);
  if (half > 0) {
    const int n = std::max(2, static_cast<int>(std::ceil(2.0 * half / kStep - 1e-9)));
    for (int k = 0; k <= n; ++k) headings.push_back(normalize_angle(goal.pose.theta - half + 2.0 * half * k / n));
  }
  bool inside = false;
  for (double theta : headings) {
    const Pose p{goal.pose.x, goal.pose.y, theta};
    if (!footprint.inside_map(p)) continue;
    inside = true;
    if (footprint.is_free(p)) return GoalFootprint::free;
  }
  return inside ? GoalFootprint::collides : GoalFootprint::outside;
}

std::optional<FailureReason> endpoint_failure(const FootprintChecker& footprint, const PlanRequest& request) {
  if (!footprint.inside_map(request.start)) return FailureReason::out_of_map;
  const GoalFootprint goal = goal_footprint(footprint, request.goal);
  if (goal == GoalFootprint::outside && request.goal.tolerance.xy == 0.0) return FailureReason::out_of_map;
  if (!footprint.is_free(request.start)) return FailureReason::start_in_collision;
  if (goal == GoalFootprint::collides && request.goal.tolerance.xy == 0.0) return FailureReason::goal_in_collision;
  return std::nullopt;
}

HybridAStar::HybridAStar(const World& world, const PlannerConfig& config, const Deadline& deadline)
    : world_(world),
      config_(valid(world, config)),
      primitives_(world, config),
      centres_(world, config.xy_resolution, deadline) {}

const PlannerConfig& HybridAStar::valid(const World& world, const PlannerConfig& config) {
  if (config.modes.empty()) throw std::invalid_argument("planner.modes: must enable at least one mode");
  using namespace limits;
  require("planner.xy_resolution", config.xy_resolution, kXyResolution);
  require("planner.spin_step [rad]", config.spin_step, Range{deg_to_rad(kSpinStepDeg.lo), deg_to_rad(kSpinStepDeg.hi)});
  require("planner.heuristic_weight", config.heuristic_weight, kHeuristicWeight);
  require("planner.heuristic_weight_max", config.heuristic_weight_max, kHeuristicWeight);
  require("planner.reverse_penalty", config.weights.reverse, kPenalty);
  require("planner.steer_penalty", config.weights.steer, kPenalty);
  require("planner.steer_change_penalty", config.weights.steer_change, kPenalty);
  require("planner.direction_change_penalty", config.weights.direction_change, kPenalty);
  require("planner.analytic_expansion_distance", config.analytic_expansion_distance, kAnalyticDistance);
  require("planner.analytic_expansion_ratio", config.analytic_expansion_ratio, kAnalyticRatio);
  require("planner.improvement_ratio", config.improvement_ratio, kImprovementRatio);
  require("planner.time_limit_ms", config.time_limit_ms, kTimeLimitMs);
  require("planner.refine_reach", config.refine_reach, kRefineReach);
  require("planner.max_expansions", config.max_expansions, Range{1.0, static_cast<double>(kMaxExpansions)});
  if (const std::string step = step_problem(world.robot().step_length(), config.xy_resolution); !step.empty())
    throw std::invalid_argument("planner.xy_resolution: " + step);
  const double cells_x = std::ceil(world.map().width() / config.xy_resolution - 1e-9);
  const double cells_y = std::ceil(world.map().height() / config.xy_resolution - 1e-9);
  if (cells_x > kMaxCellsPerSide || cells_y > kMaxCellsPerSide)
    throw std::invalid_argument("planner.xy_resolution: gives more than " + std::to_string(kMaxCellsPerSide) +
                                " cells along a side of the map");
  require("planner.theta_bins", config.theta_bins, kThetaBins);
  require("planner.steer_samples", config.steer_samples, kSteerSamples);
  require("planner.parallel_directions", config.parallel_directions, kParallelDirections);
  if (config.connection_curves < 1 || config.connection_curves > rs::kMaxCheapest)
    throw std::invalid_argument("planner.connection_curves: must be from 1 to " + std::to_string(rs::kMaxCheapest));
  if (config.improvement_min_expansions < 0)
    throw std::invalid_argument("planner: the improvement budget must not be negative");
  return config;
}

PlanResult HybridAStar::plan(const PlanRequest& request) const { return plan(request, Clock::now()); }

double HybridAStar::objective_value(const Path& path) const {
  return config_.objective == Objective::time ? path.metrics.drive_time : path.metrics.cost;
}

namespace {

/// The request's numbers as the scenario reader accepts them (common/limits.hpp): finite coordinates within
/// kMaxCoordinate, headings within kMaxHeading, a tolerance within its range.
void require_accepted(const PlanRequest& request) {
  using namespace limits;
  const Range coordinate{-kMaxCoordinate, kMaxCoordinate}, heading{-kMaxHeading, kMaxHeading};
  require("start.x", request.start.x, coordinate);
  require("start.y", request.start.y, coordinate);
  require("start.theta", request.start.theta, heading);
  require("goal.x", request.goal.pose.x, coordinate);
  require("goal.y", request.goal.pose.y, coordinate);
  if (!request.goal.tolerance.any_heading) require("goal.theta", request.goal.pose.theta, heading);
  require("goal.tolerance.xy", request.goal.tolerance.xy, Range{0.0, kMaxGoalTolerance});
  require("goal.tolerance.heading [rad]", request.goal.tolerance.heading, Range{0.0, kPi});
}

}  // namespace

PlanResult HybridAStar::plan(const PlanRequest& request, Clock::time_point started) const {
  try {
    return plan_uncancelled(request, started);
  } catch (const PlanCancelled&) {
    PlanResult result;
    result.search.modes = config_.modes;
    result.search.stopped_by = StopCause::cancelled;
    result.reason = FailureReason::cancelled;
    result.time_ms = milliseconds_since(started);
    return result;
  }
}

PlanResult HybridAStar::plan_uncancelled(const PlanRequest& request, Clock::time_point started) const {
  require_accepted(request);
  if (!contains(config_.modes, request.start_mode))
    throw std::invalid_argument("start.mode: '" + std::string(mode_name(request.start_mode)) + "' is not enabled");
  if (request.goal.mode && !contains(config_.modes, *request.goal.mode))
    throw std::invalid_argument("goal.mode: '" + std::string(mode_name(*request.goal.mode)) + "' is not enabled");
  PlanResult result;
  result.search.modes = config_.modes;
  auto finish = [&]() {
    result.time_ms = milliseconds_since(started);
    return result;
  };
  const Deadline deadline = Deadline::after(started, config_.time_limit_ms).with_cancel(request.cancel);
  if (deadline.passed()) return out_of_time(config_, TimeLimitReached("setting up the plan"), started);
  if (const auto failure = endpoint_failure(world_.footprint(), request)) {
    result.reason = *failure;
    return finish();
  }

  // Their tables are filled under the deadline too (16 M cells on the largest closed set).
  std::optional<ObstacleDistance> octile, chebyshev;
  try {
    const Vec2 goal = request.goal.pose.position();
    octile.emplace(centres_, goal, request.goal.tolerance.xy, GridMetric::octile, deadline);
    chebyshev.emplace(centres_, goal, request.goal.tolerance.xy, GridMetric::chebyshev, deadline);
  } catch (const TimeLimitReached& phase) {
    return out_of_time(config_, phase, started);
  }
  const Heuristic::Distances distances{*octile, *chebyshev};
  // The search over every enabled mode and, with single_mode_search, the start mode alone, side by side (one
  // expansion each in turn): the second runs exactly as it would on its own, but ends as soon as it cannot beat
  // the first's path any more. Side by side, the main search stops at half of the time limit, so that the
  // single-mode search has the rest to itself when time runs short.
  // (Half of what is left when the searches start: set-up before the call may have used some of the limit.)
  const bool paired = config_.modes.size() > 1 && config_.single_mode_search;
  const Clock::time_point searches_start = Clock::now();
  const Clock::time_point main_deadline =
      paired ? searches_start + (deadline.at() - std::min(searches_start, deadline.at())) / 2 : deadline.at();
  const search::SearchSetup main_setup{world_,        config_, config_.modes,       distances,
                                       primitives_,   request, main_deadline,       request.record_trace,
                                       paired ? search::Role::main : search::Role::alone};
  search::SearchOutcome main;
  std::optional<search::SearchOutcome> single;
  if (paired) {
    const search::SearchSetup single_setup{world_,   config_, {request.start_mode}, distances, primitives_,
                                           request, deadline.at(), false,
                                           search::Role::single_mode};
    search::SearchPair pair = search::run_searches(main_setup, single_setup);
    main = std::move(pair.main);
    single = std::move(pair.single_mode);
    result.single_mode = single->report;
  } else {
    main = search::run_search(main_setup);
  }
  result.search = main.report;
  result.trace = std::move(main.trace);
  result.trace_generated = std::move(main.trace_generated);
  result.trace_connections = std::move(main.trace_connections);
  result.expansions = main.report.expansions + (single ? single->report.expansions : 0);

  // The cheaper of the two paths (the faster, under the time objective), compared as the result reports them: the
  // cost or driving time evaluated on the path. Under the time objective searched by cost each search returns the
  // fastest path it found.
  const bool fastest_kept = config_.objective == Objective::time && !searches_in_seconds(config_);
  const CostModel cost(config_.weights, world_.robot(), config_.drive_speed);
  auto path_of = [&](const std::vector<PathElement>& elements) {
    return make_path(request.start, request.start_mode, elements, world_.robot(), cost);
  };
  auto returned = [&](const search::SearchOutcome& o) -> const std::vector<PathElement>& {
    return fastest_kept ? o.fastest_elements : o.elements;
  };
  std::optional<Path> main_path, single_path;
  if (main.report.found) main_path = path_of(returned(main));
  if (single && single->report.found) single_path = path_of(returned(*single));
  // The first path: the multi-modal search's, or the single-mode search's when only that one found a path.
  const bool first_from_main = main.report.found || !single;
  const SearchReport& first = first_from_main ? main.report : single->report;
  result.first_expansions = first.first_expansions;
  // When the first path is also that search's last, its cost is reported as every cost is, evaluated on the
  // path: the search's sum g + connection can differ from that in the last bit, and the first path would then
  // look cheaper than itself as the final one.
  const bool first_is_final = first.found && first.first_cost == first.best_cost;
  const std::optional<Path>& first_path = first_from_main ? main_path : single_path;
  result.first_cost = first_is_final ? objective_value(*first_path) : first.first_cost;
  if (!main_path && !single_path) {
    const bool budget = main.report.stopped_by != StopCause::none || (single && single->report.stopped_by != StopCause::none);
    result.reason = budget ? FailureReason::budget_exhausted : FailureReason::no_path;
    return finish();
  }
  if (fastest_kept) {
    take_fastest(result, main, single ? &*single : nullptr, request, deadline);
  } else {
    const bool single_wins = single_path && (!main_path || objective_value(*single_path) < objective_value(*main_path));
    result.path = std::move(single_wins ? *single_path : *main_path);
    result.source = single_wins ? PathSource::single_mode : PathSource::search;
    // A single-mode plan is the baseline a multi-modal one never costs more than: refined too, it could cost less.
    if (config_.refine && config_.modes.size() > 1) refine(result, request, deadline);
  }
  if (auto wrong = check_path(result.path, request.start, request.start_mode, request.goal, world_)) {
    result.reason = FailureReason::invalid_path;
    result.message = *wrong;
    return finish();
  }
  result.success = true;
  // The multi-modal search bounds every path of every mode (it pruned against the single-mode path, so that one
  // enters its bound too); rounding of g against the cost evaluated on the path is absorbed by the clamp.
  const double cost_of_path = objective_value(result.path);
  result.lower_bound = std::max(0.0, std::min(main.report.lower_bound, cost_of_path));
  result.gap = cost_of_path > 0.0 ? (cost_of_path - result.lower_bound) / cost_of_path : 0.0;
  return finish();
}

namespace {

/// One refinement after another, as one report: the first one's "before", the second one's "after".
RefinementReport chained(const RefinementReport& a, const RefinementReport& b) {
  if (!a.ran) return b;
  RefinementReport r = b;
  r.passes += a.passes;
  r.replaced += a.replaced;
  r.curves_checked += a.curves_checked;
  r.cost_before = a.cost_before;
  r.drive_time_before = a.drive_time_before;
  r.switches_before = a.switches_before;
  r.reversals_before = a.reversals_before;
  r.stopped_by_time = a.stopped_by_time || b.stopped_by_time;
  r.time_ms += a.time_ms;
  return r;
}

}  // namespace

void HybridAStar::take_fastest(PlanResult& result, const search::SearchOutcome& main,
                               const search::SearchOutcome* single, const PlanRequest& request,
                               const Deadline& deadline) const {
  const CostModel cost(config_.weights, world_.robot(), config_.drive_speed);
  auto candidate = [&](const std::vector<PathElement>& elements, PathSource source) {
    PlanResult c;
    c.path = make_path(request.start, request.start_mode, elements, world_.robot(), cost);
    c.source = source;
    return c;
  };
  const bool refining = config_.refine && config_.modes.size() > 1;
  // The cost objective's plan, as that objective makes it (the cheaper searched path, refined for cost), then
  // refined for time: the plan is never slower than it.
  const bool main_found = main.report.found, single_found = single && single->report.found;
  std::vector<PlanResult> candidates;
  {
    PlanResult cheapest = main_found ? candidate(main.elements, PathSource::search) : PlanResult{};
    if (single_found) {
      PlanResult alone = candidate(single->elements, PathSource::single_mode);
      if (!main_found || alone.path.metrics.cost < cheapest.path.metrics.cost) cheapest = std::move(alone);
    }
    if (refining) refine(cheapest, request, deadline, Objective::cost);
    candidates.push_back(std::move(cheapest));
  }
  // The multi-modal search's cheapest path refined for time alone, and each search's fastest path (each once).
  std::vector<PathMetrics> searched;  // the same path twice has the same figures
  auto add = [&](const std::vector<PathElement>& elements, PathSource source) {
    PlanResult c = candidate(elements, source);
    const PathMetrics& m = c.path.metrics;
    for (const PathMetrics& other : searched)
      if (other.cost == m.cost && other.drive_time == m.drive_time && other.length == m.length) return;
    searched.push_back(m);
    candidates.push_back(std::move(c));
  };
  if (main_found && refining) add(main.elements, PathSource::search);
  if (main_found) add(main.fastest_elements, PathSource::search);
  if (single_found) add(single->fastest_elements, PathSource::single_mode);
  std::size_t fastest = 0;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (refining) {
      const RefinementReport before = candidates[i].refinement;
      refine(candidates[i], request, deadline, Objective::time);
      candidates[i].refinement = chained(before, candidates[i].refinement);
    }
    if (candidates[i].path.metrics.drive_time < candidates[fastest].path.metrics.drive_time) fastest = i;
  }
  result.path = std::move(candidates[fastest].path);
  result.source = candidates[fastest].source;
  result.refinement = candidates[fastest].refinement;
}

void HybridAStar::refine(PlanResult& result, const PlanRequest& request, const Deadline& deadline) const {
  refine(result, request, deadline, config_.objective);
}

void HybridAStar::refine(PlanResult& result, const PlanRequest& request, const Deadline& deadline,
                         Objective objective) const {
  const bool for_time = objective == Objective::time;
  const ModalConnector curves(world_.robot(), config_.weights,
                              for_time ? std::optional<MotionLimits>(drive_limits(world_.robot(), config_.drive_speed))
                                       : std::nullopt);
  const CostModel cost(config_.weights, world_.robot(), config_.drive_speed);
  // A stop costs seconds that a longer replacement removes with the pieces around it: refining for time reaches
  // twice as far (docs/planner.md, "Planning for time").
  const double reach = for_time ? kTimeRefineReachFactor * config_.refine_reach : config_.refine_reach;
  RefinementOptions options{config_.modes, reach};
  options.for_time = for_time;
  try {
    result.path = refine_path(result.path, world_, curves, cost, request.goal.mode, options, result.refinement, deadline);
  } catch (const TimeLimitReached&) {
    // The searched path stands, and the report says why.
    result.refinement.stopped_by_time = true;
    result.refinement.replaced = 0;
    result.refinement.cost_after = result.refinement.cost_before;
    result.refinement.drive_time_after = result.refinement.drive_time_before;
    result.refinement.switches_after = result.refinement.switches_before;
    result.refinement.reversals_after = result.refinement.reversals_before;
  }
}

RobotParams planning_robot(const Scenario& scenario) {
  RobotParams grown = scenario.robot;
  grown.length += 2.0 * scenario.planner.clearance;
  grown.width += 2.0 * scenario.planner.clearance;
  return grown;
}

ScenarioPlanner::ScenarioPlanner(const Scenario& scenario, const Deadline& deadline)
    : clearance_(scenario.planner.clearance),
      world_(scenario.map, scenario.robot, deadline),
      planner_(world_, planner_config(scenario), deadline) {
  if (clearance_ <= 0) return;
  grown_world_ = std::make_unique<World>(scenario.map, planning_robot(scenario), deadline);
  grown_planner_ = std::make_unique<HybridAStar>(*grown_world_, planner_config(scenario), deadline);
}

PlanResult ScenarioPlanner::plan(const PlanRequest& request, Clock::time_point started,
                                 const std::optional<trajectory::TrajectoryOptions>& trajectory) const {
  const auto with_trajectory = [&](PlanResult result, const World& world) {
    if (result.success && trajectory)
      result.trajectory = trajectory::make_trajectory(result.path, world, *trajectory, world_.footprint());
    return result;
  };
  if (grown_planner_) {
    PlanResult result = grown_planner_->plan(request, started);
    if (result.reason == FailureReason::cancelled) return result;
    if (result.success) {
      result.clearance = clearance_;
      return with_trajectory(std::move(result), *grown_world_);
    }
  }  // no path keeps the clearance (or the start or goal lacks it): the path may touch, and says so
  return with_trajectory(planner_.plan(request, started), world_);
}

namespace {

/// Builds the scenario's planners under planner.time_limit_ms (counted from the call, set-up included) and hands them
/// to `use`; a set-up the limit cuts short gives the failed result out_of_time makes.
template <typename Use>
PlanResult with_planners(const Scenario& scenario, Use&& use) {
  const Clock::time_point started = Clock::now();
  try {
    const ScenarioPlanner planners(scenario, Deadline::after(started, scenario.planner.time_limit_ms));
    return use(planners, started);
  } catch (const TimeLimitReached& phase) {
    return out_of_time(scenario.planner, phase, started);
  }
}

std::optional<trajectory::TrajectoryOptions> trajectory_of(const Scenario& scenario) {
  if (!scenario.trajectory.enabled) return std::nullopt;
  return scenario.trajectory;
}

}  // namespace

PlanResult plan_scenario(const Scenario& scenario, bool record_trace) {
  return with_planners(scenario, [&](const ScenarioPlanner& planners, Clock::time_point started) {
    return planners.plan(plan_request(scenario, record_trace), started, trajectory_of(scenario));
  });
}

TrackedPlan track_scenario(Scenario scenario, const tracking::TrackingOptions& options, bool raw) {
  tracking::require_accepted(options);
  scenario.trajectory.enabled = true;
  if (raw) scenario.trajectory.smooth = false;
  TrackedPlan out;
  out.plan = with_planners(scenario, [&](const ScenarioPlanner& planners, Clock::time_point started) {
    PlanResult result = planners.plan(plan_request(scenario), started, trajectory_of(scenario));
    if (result.trajectory) out.run = tracking::track(*result.trajectory, planners.world(), options);
    return result;
  });
  return out;
}

}  // namespace quadsteer
