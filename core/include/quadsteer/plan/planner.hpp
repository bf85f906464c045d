// The multi-modal Hybrid A* planner (paper, "Methodology", Algorithm 1) over the 4-D state (x, y, θ, m),
// returning the cheapest path it can find rather than the first: every terminal connection is a candidate,
// the cheapest is kept (the incumbent), and the search goes on until no open node can lead to a cheaper one
// or an improvement budget is spent (docs/planner.md, "When the search stops"). With several modes the start
// mode alone is searched too, exactly as on its own, and the cheaper path is returned: enabling modes never
// returns a costlier path than that single-mode search. The single-mode baseline is the same search with one mode.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "quadsteer/path/goal.hpp"
#include "quadsteer/path/path.hpp"
#include "quadsteer/plan/scenario.hpp"
#include "quadsteer/refine/refinement.hpp"
#include "quadsteer/search/heuristic.hpp"
#include "quadsteer/search/plan_request.hpp"
#include "quadsteer/search/planner_config.hpp"
#include "quadsteer/search/primitives.hpp"
#include "quadsteer/search/search_report.hpp"
#include "quadsteer/tracking/tracker.hpp"
#include "quadsteer/world/world.hpp"

namespace quadsteer {

namespace search {
struct SearchOutcome;  // search/search.hpp, internal to the planner
}

enum class FailureReason {
  none,
  start_in_collision,
  goal_in_collision,
  out_of_map,
  no_path,           ///< every reachable node was searched (below the incumbent bound, if any)
  budget_exhausted,  ///< max_expansions or time_limit_ms ran out before any path was found
  invalid_path,      ///< the path found failed the planner's own check (a defect: see PlanResult::message)
  cancelled,         ///< the request's cancel check stopped the plan (PlanRequest::cancel): no path
};

std::string_view reason_name(FailureReason reason);

/// Which search produced the returned path.
enum class PathSource {
  search,       ///< the search over every enabled mode
  single_mode,  ///< the start mode's single-mode search, whose path was cheaper
};

/// "search" or "single_mode", as in metrics.produced_by.
std::string_view source_name(PathSource source);

struct PlanResult {
  bool success = false;
  FailureReason reason = FailureReason::none;
  std::string message;  ///< for invalid_path: what the check found
  Path path;            ///< the path when successful
  PathSource source = PathSource::search;
  SearchReport search;                      ///< the search over every enabled mode
  std::optional<SearchReport> single_mode;  ///< the start mode's search alone, when one ran
  int expansions = 0;                ///< nodes expanded by all of the plan's searches
  int first_expansions = 0;  ///< the expansions the multi-modal search took to its first path (the single-mode
                             ///< search's, when only that one found a path)
  double first_cost = 0.0;   ///< that first path's cost (its driving time under the time objective)
  /// No path costs less than this (within the search's discretization: docs/planner.md, "The proven gap"): the
  /// multi-modal search's bound over everything it left unexpanded, at most the path's cost. Set on success. In the
  /// objective's units: metres of cost, or seconds under Objective::time.
  double lower_bound = 0.0;
  /// (objective − lower_bound) / objective: the path is proved within this fraction of the best possible.
  double gap = 0.0;
  /// What refinement did to the searched path (ran == false: planner.refine is off, or no path was found).
  RefinementReport refinement;
  double time_ms = 0.0;              ///< wall time of the whole plan() call: set-up, searches and the path [ms]
  std::vector<TraceNode> trace;      ///< the main search's expanded nodes in order (only when requested)
  std::vector<TraceGenerated> trace_generated;    ///< with the trace: the nodes it added to its open list, in order
  std::vector<TraceConnection> trace_connections;  ///< with the trace: each terminal connection that improved its path
  /// The path as a drivable trajectory: plan_scenario computes it for a successful plan unless the scenario's
  /// trajectory.enabled is false; HybridAStar::plan leaves it empty (call trajectory::make_trajectory).
  std::optional<trajectory::Trajectory> trajectory;
  /// The clearance the plan keeps from obstacles by construction (plan_scenario): planner.clearance, or 0 when no
  /// path keeps it (or the start or the goal lacks it) and the plan was made with the true footprint.
  double clearance = 0.0;

  /// The budget that stopped the main search, or the single-mode search's when the main one ended by itself.
  StopCause stopped_by() const;
  /// Every search of the plan converged: within the discretization, no cheaper path was left to find.
  bool converged() const { return search.converged && (!single_mode || single_mode->converged); }
};

/// The scenario's planner settings, with driving times taken at its trajectory's v_max (PlannerConfig::drive_speed):
/// what a planner built for the scenario uses, so that a plan's time is the one its trajectory drives.
PlannerConfig planner_config(const Scenario& scenario);

/// The robot plan_scenario plans with: the scenario's, its body grown by planner.clearance on every side.
RobotParams planning_robot(const Scenario& scenario);

/// The request a scenario describes.
PlanRequest plan_request(const Scenario& scenario, bool record_trace = false);

/// Where a footprint at the goal position stands, over the headings the goal accepts, every 5° at most (any heading:
/// the full turn; a heading tolerance: the whole interval θ ± tolerance, its ends included):
/// free at one of them at least, colliding at all of them, or outside the map at all of them.
enum class GoalFootprint { free, collides, outside };
GoalFootprint goal_footprint(const FootprintChecker& footprint, const Goal& goal);

/// Why a request cannot be planned at all, before any search: start or goal outside the map or colliding. A
/// goal region whose centre collides may still be reached by a path ending elsewhere in it, so only a goal
/// without a position tolerance fails here.
std::optional<FailureReason> endpoint_failure(const FootprintChecker& footprint, const PlanRequest& request);

class HybridAStar {
 public:
  /// `world` must outlive the planner. Throws std::invalid_argument for a configuration outside common/limits.hpp's
  /// ranges (or one whose motion primitives would exceed limits::kMaxPrimitiveChecks), and TimeLimitReached once
  /// `deadline` has passed while it builds its tables.
  HybridAStar(const World& world, const PlannerConfig& config, const Deadline& deadline = {});
  /// A temporary world would be destroyed before the planner that refers to it: build the World first.
  HybridAStar(World&& world, const PlannerConfig& config, const Deadline& deadline = {}) = delete;

  /// Plans within config().time_limit_ms from now. Throws std::invalid_argument for a start or goal mode that is not
  /// enabled, or a request outside common/limits.hpp's ranges (non-finite or beyond ±1e9 m, headings beyond ±1e6 rad).
  PlanResult plan(const PlanRequest& request) const;
  /// Plans within config().time_limit_ms from `started`: the time since then (set-up before the call) counts.
  /// A request whose cancel check answers true returns FailureReason::cancelled within one check interval.
  PlanResult plan(const PlanRequest& request, Clock::time_point started) const;

  const PlannerConfig& config() const { return config_; }
  const World& world() const { return world_; }
  /// What the planner minimises, on a path: its cost, or under Objective::time its driving time.
  double objective_value(const Path& path) const;

 private:
  /// `config`, or std::invalid_argument when it is unusable (checked before the members below are built).
  static const PlannerConfig& valid(const World& world, const PlannerConfig& config);
  /// plan() but for cancellation, which it leaves to plan() as PlanCancelled.
  PlanResult plan_uncancelled(const PlanRequest& request, Clock::time_point started) const;
  /// Refines result.path in place (refine/refinement.hpp) for the objective, keeping it when the time runs out first.
  void refine(PlanResult& result, const PlanRequest& request, const Deadline& deadline) const;
  void refine(PlanResult& result, const PlanRequest& request, const Deadline& deadline, Objective objective) const;
  /// Under the time objective searched by cost: the fastest of the cost objective's plan and each search's fastest
  /// path, each refined for time (docs/planner.md, "Planning for time").
  void take_fastest(PlanResult& result, const search::SearchOutcome& main,
                    const search::SearchOutcome* single, const PlanRequest& request, const Deadline& deadline) const;

  const World& world_;
  PlannerConfig config_;
  MotionPrimitives primitives_;  ///< the steps of every mode with their collision samples, shared by every plan
  CentreGrid centres_;           ///< the 2-D heuristic's grid, shared likewise (built after the cheap checks)
};

/// A scenario's planners, built once: its World and HybridAStar, and with planner.clearance > 0 those of its robot
/// grown by the clearance (planning_robot). plan_scenario builds one per call; the module's createPlanner() keeps one
/// per Planner and plans many requests in it.
class ScenarioPlanner {
 public:
  /// Throws std::invalid_argument as World and HybridAStar do, TimeLimitReached once `deadline` has passed.
  explicit ScenarioPlanner(const Scenario& scenario, const Deadline& deadline = {});
  ScenarioPlanner(const ScenarioPlanner&) = delete;
  ScenarioPlanner& operator=(const ScenarioPlanner&) = delete;

  /// Plans `request`: with planner.clearance in the grown world first (PlanResult::clearance set), and in the true one
  /// where no path keeps the clearance or the start or the goal lacks it. With `trajectory`, a successful plan gets
  /// its trajectory, smoothed in the world it was planned in and its clearance measured against the true footprint.
  PlanResult plan(const PlanRequest& request, Clock::time_point started,
                  const std::optional<trajectory::TrajectoryOptions>& trajectory) const;

  /// The scenario's own world (the robot's true footprint) and its planner.
  const World& world() const { return world_; }
  const HybridAStar& planner() const { return planner_; }

 private:
  double clearance_;
  World world_;
  HybridAStar planner_;
  std::unique_ptr<World> grown_world_;
  std::unique_ptr<HybridAStar> grown_planner_;
};

/// The one-shot plan of the CLI and the module: builds the world and the planner for `scenario` and plans its
/// request, with planner.time_limit_ms counting from the call, set-up included (the trajectory back-end, which runs
/// after a successful plan, is not under the limit: its work is linear in the path's length) (on a 4000 × 4000 map the
/// distance field alone takes a few hundred milliseconds). A set-up cut short by the limit returns a failed
/// result (budget_exhausted, stopped by time, the phase in `message`). Throws std::invalid_argument as World and
/// HybridAStar do.
PlanResult plan_scenario(const Scenario& scenario, bool record_trace = false);

/// A plan and, when it succeeded, the simulated robot's run along its trajectory.
struct TrackedPlan {
  PlanResult plan;
  std::optional<tracking::TrackingResult> run;
};

/// What `quadsteer track` and the module's track() do: plan_scenario with the trajectory made whatever
/// trajectory.enabled says (`raw`: not smoothed, the planner's path stopping at every steer step), then
/// tracking::track of it in the world the plan was checked against (the robot's true footprint, not a second one).
/// Throws std::invalid_argument for tracking options outside their ranges before anything is planned.
TrackedPlan track_scenario(Scenario scenario, const tracking::TrackingOptions& options, bool raw = false);

}  // namespace quadsteer
