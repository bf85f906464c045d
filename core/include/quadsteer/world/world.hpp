// Everything the planner plans in: the occupancy grid with its distance field, the robot,
// and the footprint validity checker bound to both. Built once per scenario.
#pragma once

#include "quadsteer/kinematics/robot.hpp"
#include "quadsteer/world/collision.hpp"
#include "quadsteer/world/grid_map.hpp"

namespace quadsteer {

class World {
 public:
  /// Throws std::invalid_argument for robot parameters outside common/limits.hpp's ranges (require_accepted), a map
  /// outside them (its resolution, origin, size, and at most limits::kMaxCellsPerSide cells a side, as the scenario
  /// reader) or an unusable one (GridMap::build), and TimeLimitReached once `deadline` has passed while it builds.
  World(const MapSpec& map, const RobotParams& robot, const Deadline& deadline = {});

  // The checker refers to the map inside this object, so a World stays where it was built.
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const GridMap& map() const { return map_; }
  const Robot& robot() const { return robot_; }
  const FootprintChecker& footprint() const { return footprint_; }

 private:
  GridMap map_;
  Robot robot_;
  FootprintChecker footprint_;
};

}  // namespace quadsteer
