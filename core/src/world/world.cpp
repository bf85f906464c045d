#include "quadsteer/world/world.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "quadsteer/common/limits.hpp"

namespace quadsteer {

namespace {

/// The map as the scenario reader accepts it (common/limits.hpp), so a library caller gets the same refusal: a resolution in
/// range, at most kMaxCellsPerSide cells along either side, the origin within kMaxCoordinate. GridMap::build
/// itself checks only what its own arithmetic needs.
void require_accepted(const MapSpec& map) {
  using namespace limits;
  require("map.resolution", map.resolution, kMapResolution);
  require("map.origin.x", map.origin.x(), Range{-kMaxCoordinate, kMaxCoordinate});
  require("map.origin.y", map.origin.y(), Range{-kMaxCoordinate, kMaxCoordinate});
  const Range extent{kMapResolution.lo, 2.0 * kMaxCoordinate};
  require("map.width", map.width, extent);
  require("map.height", map.height, extent);
  const double cols = std::ceil(map.width / map.resolution - 1e-9), rows = std::ceil(map.height / map.resolution - 1e-9);
  if (cols > kMaxCellsPerSide || rows > kMaxCellsPerSide)
    throw std::invalid_argument("map: " + std::to_string(static_cast<long long>(cols)) + " x " +
                                std::to_string(static_cast<long long>(rows)) + " cells (width/resolution x " +
                                "height/resolution); at most " + std::to_string(kMaxCellsPerSide) + " along a side");
}

/// The robot and the map's size are checked before the map is built: they are cheap to check, the map may be large.
GridMap build_for(const MapSpec& map, const RobotParams& robot, const Deadline& deadline) {
  require_accepted(robot);
  require_accepted(map);
  return GridMap::build(map, deadline);
}

}  // namespace

World::World(const MapSpec& map, const RobotParams& robot, const Deadline& deadline)
    : map_(build_for(map, robot, deadline)),
      robot_(robot),
      footprint_(map_, robot.length, robot.width, deadline) {}

}  // namespace quadsteer
