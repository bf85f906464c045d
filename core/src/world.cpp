#include "quadsteer/world.hpp"

namespace quadsteer {

namespace {

/// The robot is checked before the map is built: its ranges are cheap to check, the map may be large.
GridMap build_for(const MapSpec& map, const RobotParams& robot, const Deadline& deadline) {
  require_accepted(robot);
  return GridMap::build(map, deadline);
}

}  // namespace

World::World(const MapSpec& map, const RobotParams& robot, const Deadline& deadline)
    : map_(build_for(map, robot, deadline)),
      robot_(robot),
      footprint_(map_, robot.length, robot.width, deadline) {}

}  // namespace quadsteer
