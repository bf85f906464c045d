// docs/cpp-api.md, "Build a world in code" and "Plan": a map with the three obstacle shapes, the paper's robot and
// planner settings, one plan, a goal region, and a map from an occupancy raster — no JSON anywhere.
// Every check compares with something computed here, not by the planner; a failed check exits 1 with a message.
// [snippet:includes]
#include <iostream>

#include "quadsteer/plan/planner.hpp"

using namespace quadsteer;
// [end-snippet]

#include "check.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <string>

namespace {

using example::check;

/// Independent of the planner's own checker: the robot rectangle at every waypoint against the exact shapes.
void check_collision_free(const Path& path, const MapSpec& map, const RobotParams& robot) {
  for (const Waypoint& w : path.waypoints) {
    const OrientedRect body{{w.pose.x, w.pose.y}, w.pose.theta, robot.length / 2, robot.width / 2};
    for (const Vec2& c : body.corners())
      check(c.x() > map.origin.x() && c.x() < map.origin.x() + map.width && c.y() > map.origin.y() &&
                c.y() < map.origin.y() + map.height,
            "a waypoint's footprint leaves the map");
    for (const Obstacle& o : map.obstacles) check(!intersects(body, o), "a waypoint's footprint hits an obstacle");
  }
}

}  // namespace

int main() {
  std::cout << std::fixed << std::setprecision(2);
  // [snippet:map]
  MapSpec map;
  map.width = 12.0;         // [m] along x
  map.height = 8.0;         // [m] along y
  map.resolution = 0.05;    // [m] side of an occupancy cell
  map.origin = {0.0, 0.0};  // [m] world coordinates of the lower-left corner
  map.obstacles.push_back(RectObstacle{5.0, 0.0, 0.3, 5.0});  // lower-left corner x, y; width w, height h
  map.obstacles.push_back(CircleObstacle{8.5, 5.5, 0.6});     // centre x, y; radius r
  map.obstacles.push_back(PolygonObstacle{{{1.5, 5.0}, {3.5, 5.0}, {2.5, 7.0}}});  // vertices in order
  // [end-snippet]

  // [snippet:robot-and-planner]
  RobotParams robot;  // paper Table I; angles in radians
  PlannerConfig config;  // paper Table II; modes ackermann, lateral, parallel (spin is off)
  config.modes.push_back(Mode::spin);  // turn in place too
  config.time_limit_ms = 2000.0;       // [ms] the whole plan() call
  // [end-snippet]

  // The defaults are the paper's Table I and Table II.
  check(robot.length == 1.00 && robot.width == 0.62 && robot.wheelbase == 0.68 && robot.track == 0.52,
        "Table I body and axles");
  check(std::abs(robot.max_steer - kPi / 6) < 1e-15 && std::abs(robot.max_steer_rate - 2 * kPi) < 1e-15,
        "Table I steering: 30 deg, 360 deg/s");
  check(robot.v_ref == 1.0 && robot.dt == 0.2 && robot.t_switch == 0.5 && robot.a_max == 2.0, "Table I motion");
  const PlannerConfig defaults;
  check(defaults.weights.reverse == 2.0 && defaults.weights.steer == 1.0 && defaults.weights.steer_change == 1.0 &&
            defaults.weights.direction_change == 1.0,
        "Table II weights");
  check(defaults.modes == std::vector<Mode>{Mode::ackermann, Mode::lateral, Mode::parallel}, "default modes");
  check(defaults.xy_resolution == 0.1 && defaults.theta_bins == 72, "default discretization");

  // [snippet:plan]
  const World world(map, robot);             // rasterizes the map, builds the distance field
  const HybridAStar planner(world, config);  // keeps a reference: `world` must outlive it

  PlanRequest request;
  request.start = {1.0, 1.0, 0.0};  // x [m], y [m], heading θ [rad]
  request.start_mode = Mode::ackermann;
  request.goal.pose = {10.0, 2.0, kPi / 2};  // exact by default

  const PlanResult result = planner.plan(request);
  if (!result.success) {
    std::cerr << "no plan: " << reason_name(result.reason) << '\n';
    return 1;
  }
  const PathMetrics& m = result.path.metrics;
  std::cout << "length " << m.length << " m, cost " << m.cost << ", " << m.switches << " switches, " << m.reversals
            << " reversals, " << result.expansions << " expansions, " << result.time_ms << " ms\n";
  // [end-snippet]

  check(world.map().cols() == 240 && world.map().rows() == 160, "12 m x 8 m at 0.05 m is 240 x 160 cells");
  const Pose end = result.path.waypoints.back().pose;
  check(std::hypot(end.x - 10.0, end.y - 2.0) <= kGoalPositionSlack, "the path ends at the goal position");
  check(std::abs(angle_difference(end.theta, kPi / 2)) <= kGoalHeadingSlack, "the path ends at the goal heading");
  check(m.length > std::hypot(10.0 - 1.0, 2.0 - 1.0), "around the wall: longer than the straight line");
  check_collision_free(result.path, map, robot);

  // [snippet:goal-region]
  PlanRequest to_region = request;
  to_region.goal.pose = {10.0, 6.5, 0.0};
  to_region.goal.tolerance.xy = 0.5;           // [m] end anywhere within 0.5 m of (10, 6.5)
  to_region.goal.tolerance.any_heading = true;  // at any heading (or: tolerance.heading [rad] around pose.theta)
  to_region.goal.mode = Mode::lateral;          // and arrive in lateral mode
  const PlanResult region = planner.plan(to_region);
  // [end-snippet]

  check(region.success, "plan to the goal region");
  const Waypoint& last = region.path.waypoints.back();
  std::cout << "goal region: ends " << std::hypot(last.pose.x - 10.0, last.pose.y - 6.5) << " m from (10, 6.5) in "
            << mode_name(last.mode) << ", length " << region.path.metrics.length << " m\n";
  check(std::hypot(last.pose.x - 10.0, last.pose.y - 6.5) <= 0.5 + kGoalPositionSlack, "ends inside the region");
  check(last.mode == Mode::lateral, "ends in the goal mode");
  check(region.path.metrics.length < result.path.metrics.length + 5.0, "a region is no harder to reach");
  check_collision_free(region.path, map, robot);

  // [snippet:raster]
  // An occupancy grid you already have (a costmap, a SLAM map): row 0 at the bottom (y = origin.y), 1 = occupied.
  MapSpec grid;
  grid.width = 8.0;
  grid.height = 4.0;
  grid.resolution = 0.1;  // the raster's cell [m]
  grid.raster_cols = 80;  // = width / resolution
  grid.raster_rows = 40;  // = height / resolution
  grid.raster.assign(80 * 40, 0);
  for (int row = 0; row < 28; ++row)
    for (int col = 40; col < 43; ++col) grid.raster[row * 80 + col] = 1;  // a wall from y = 0 to 2.8 m at x = 4 m
  grid.obstacles.push_back(CircleObstacle{6.5, 3.3, 0.3});  // exact shapes may be drawn on top

  const World raster_world(grid, robot);
  // [end-snippet]

  const HybridAStar raster_planner(raster_world, config);
  PlanRequest across;
  across.start = {1.5, 1.0, 0.0};
  across.goal.pose = {6.5, 1.0, 0.0};
  const PlanResult around = raster_planner.plan(across);

  check(raster_world.map().occupied(41, 10) && !raster_world.map().occupied(41, 30), "the wall is in the grid");
  check(around.success, "plan around the raster wall");
  double highest = 0.0;
  for (const Waypoint& w : around.path.waypoints) highest = std::max(highest, w.pose.y);
  std::cout << "raster map: length " << around.path.metrics.length << " m, highest y " << highest << " m\n";
  // The robot's half width is 0.31 m: to pass the wall's end at y = 2.8 m its centre must rise above 3.1 m.
  check(highest > 2.8 + robot.width / 2, "the path passes above the wall's end");
  return 0;
}
