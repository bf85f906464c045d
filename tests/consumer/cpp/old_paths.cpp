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

// main.cpp's corridor planned again with nothing but what the 0.3 paths declare: the same types, the same planner.
quadsteer::PlanResult plan_through_0_3_headers(const quadsteer::World& world, const quadsteer::PlannerConfig& config,
                                               const quadsteer::PlanRequest& request) {
  return quadsteer::HybridAStar(world, config).plan(request);
}

}  // namespace consumer
