#include "quadsteer/world.hpp"

namespace quadsteer {

World::World(const MapSpec& map, const RobotParams& robot)
    : map_(GridMap::build(map)), robot_(robot), footprint_(map_, robot.length, robot.width) {}

}  // namespace quadsteer
