// The check of a planned path that does not trust the planner (nor its own check, path_check.hpp): exact obstacle
// shapes, the map's edges, start, goal region and mode, waypoint spacing and the cost's terms. `quadsteer sweep`
// runs it on every path, and the fuzz_plan target on every success.
#pragma once

#include <string>

#include "quadsteer/path/path.hpp"
#include "quadsteer/plan/scenario.hpp"

namespace quadsteer::tools {

/// What is wrong with `path` as a solution of `s`, or "" when nothing is: it starts at the start, ends in the goal
/// within 1e-6 m and 1e-6 rad (or inside its region, and in goal.mode when set), every waypoint's rectangle is
/// inside the map and touches no obstacle's exact shape, waypoints are at most 5 cm of travel apart, and the cost
/// is the sum of its terms. A path needs two waypoints unless it starts in the goal already.
std::string independent_check(const Scenario& s, const Path& path);

/// What is wrong with `t` as the trajectory of `path` (which passed independent_check), or "": its samples run from
/// t = 0 at the path's start to the path's end, time increases, |v| ≤ v_max, and between samples the speed changes
/// at most at a_max and every wheel turns at most at φ̇max (finite differences); the robot is at rest at every
/// segment boundary; everything the smoother made is inside the map and touches no obstacle's exact shape (poses every
/// centimetre, and every sample on it; the planner's own pieces are its path, whose waypoints independent_check
/// checks); and it takes no longer than the raw path.
std::string independent_trajectory_check(const Scenario& s, const Path& path, const trajectory::Trajectory& t);

}  // namespace quadsteer::tools
