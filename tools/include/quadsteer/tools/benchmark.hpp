// Internal header: not installed, not part of the API (docs/packaging.md, "Public and internal headers").
// Timing the planner: one loop shared by `quadsteer bench` and the WebAssembly module's benchmarkPlan(),
// so native and WASM figures come from the same code doing the same work (docs/wasm.md, "Performance"); and the
// same loop around the trajectory back-end, for the share of a plan's time it takes.
#pragma once

#include <vector>

#include "quadsteer/plan/planner.hpp"
#include "quadsteer/trajectory/trajectory.hpp"
#include "quadsteer/world/world.hpp"

namespace quadsteer {

struct TimedPlans {
  PlanResult first;              ///< the first timed run's result (the search is deterministic)
  std::vector<double> times_ms;  ///< steady_clock time around each plan() call [ms]
};

/// Plans `request` `repeat` (≥ 1) times with one planner, as a robot re-planning in a known map does: the
/// world's tables and the planner's heuristic grid are built once, outside the timed calls. One untimed plan
/// goes first: the first plan after building a world runs on cold caches (and, natively, page-faults its
/// fresh memory), 1.5–3× slower than the ones after it.
TimedPlans time_plans(const HybridAStar& planner, const PlanRequest& request, int repeat);

struct TimedTrajectories {
  trajectory::Trajectory first;  ///< the first timed run's trajectory (make_trajectory is deterministic)
  std::vector<double> times_ms;  ///< steady_clock time around each make_trajectory() call [ms]
};

/// The trajectory back-end on `path` (a path the planner returned for `world`) `repeat` (≥ 1) times, after one
/// untimed call, as time_plans does for the search: what the back-end adds to a plan's time.
TimedTrajectories time_trajectories(const Path& path, const World& world, const trajectory::TrajectoryOptions& options,
                                    int repeat);

/// The median of `values` (the mean of the middle two for an even count); 0 when empty.
double median(std::vector<double> values);

}  // namespace quadsteer
