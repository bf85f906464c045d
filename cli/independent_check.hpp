// The check of a planned path that does not trust the planner (nor its own check, path_check.hpp): exact obstacle
// shapes, the map's edges, start, goal region and mode, waypoint spacing and the cost's terms. `quadsteer sweep`
// runs it on every path, and the fuzz_plan target on every success.
#pragma once

#include <string>

#include "quadsteer/path.hpp"
#include "quadsteer/scenario.hpp"

namespace quadsteer::cli {

/// What is wrong with `path` as a solution of `s`, or "" when nothing is: it starts at the start, ends in the goal
/// within 1e-6 m and 1e-6 rad (or inside its region, and in goal.mode when set), every waypoint's rectangle is
/// inside the map and touches no obstacle's exact shape, waypoints are at most 5 cm of travel apart, and the cost
/// is the sum of its terms. A path needs two waypoints unless it starts in the goal already.
std::string independent_check(const Scenario& s, const Path& path);

}  // namespace quadsteer::cli
