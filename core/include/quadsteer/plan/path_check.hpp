// The planner's own check of a path before it reports success: a result that says success must be true.
// Cheap enough to run on every plan (a few microseconds per metre of path).
#pragma once

#include <optional>
#include <string>

#include "quadsteer/path/goal.hpp"
#include "quadsteer/path/path.hpp"
#include "quadsteer/world/world.hpp"

namespace quadsteer {

/// What a path must satisfy: it starts at `start` in `start_mode`, every piece joins the previous one and
/// keeps its mode's limits (steer within φmax, parallel keeps the heading, spin stays in place) and is
/// collision-free all along — between its waypoints too, certified on the occupancy grid or else checked against
/// the exact obstacle geometry every millimetre of travel — and inside the map, every waypoint is free, it ends in
/// `goal` (and in goal.mode when set), every number is finite, and the cost is the sum of its terms. Returns what
/// is wrong, or nullopt.
std::optional<std::string> check_path(const Path& path, const Pose& start, Mode start_mode, const Goal& goal,
                                      const World& world);

}  // namespace quadsteer
