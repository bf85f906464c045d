// The 0.3 header paths, which 0.4 keeps as forwarding headers for one minor version (CHANGELOG.md): a consumer
// written against 0.3 still compiles, and plans exactly as through the new paths (main.cpp compares the two).
#include <quadsteer/collision.hpp>
#include <quadsteer/cost.hpp>
#include <quadsteer/deadline.hpp>
#include <quadsteer/errors.hpp>
#include <quadsteer/geometry.hpp>
#include <quadsteer/goal.hpp>
#include <quadsteer/grid_map.hpp>
#include <quadsteer/limits.hpp>
#include <quadsteer/motion.hpp>
#include <quadsteer/obstacle.hpp>
#include <quadsteer/path.hpp>
#include <quadsteer/path_check.hpp>
#include <quadsteer/planner.hpp>
#include <quadsteer/planner_config.hpp>
#include <quadsteer/robot.hpp>
#include <quadsteer/scenario.hpp>
#include <quadsteer/world.hpp>

namespace consumer {

// The corridor of main.cpp, built and planned with nothing but what the 0.3 paths declare.
quadsteer::PlanResult plan_through_0_3_headers() {
  using namespace quadsteer;
  MapSpec map;
  map.width = 6.0;
  map.height = 6.0;
  map.obstacles = {RectObstacle{0.0, 0.0, 2.4, 6.0}, RectObstacle{3.6, 0.0, 2.4, 6.0}, CircleObstacle{3.0, 0.1, 0.05}};
  const World world(map, RobotParams{});
  PlannerConfig config;
  config.modes = {Mode::ackermann, Mode::lateral};
  config.weights = CostWeights{};
  const PlanRequest request{Pose{3.0, 5.0, 0.0}, Mode::ackermann, Goal{Pose{3.0, 1.0, 0.0}, {}, {}}};
  return HybridAStar(world, config).plan(request);
}

}  // namespace consumer
