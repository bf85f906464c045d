// [snippet:quickstart]
#include <cstdio>
#include <quadsteer/plan/planner.hpp>

int main() {
  using namespace quadsteer;
  MapSpec map;  // 10 m × 5 m, with a 1 m × 3 m wall between start and goal
  map.width = 10.0, map.height = 5.0, map.obstacles = {RectObstacle{4.0, 0.0, 1.0, 3.0}};
  const World world(map, RobotParams{});  // the paper's robot (Table I)
  const PlanResult r = HybridAStar(world, PlannerConfig{}).plan({{1, 1, 0}, Mode::ackermann, Goal{{9, 1, 0}, {}, {}}});
  const Pose end = r.path.waypoints.empty() ? Pose{} : r.path.waypoints.back().pose;
  std::printf("%s: %.2f m, mode switches: %d, ends at (%.2f, %.2f, %.2f)\n", r.success ? "path" : "no path",
              r.path.metrics.length, r.path.metrics.switches, end.x, end.y, end.theta);
  return r.success ? 0 : 1;
}
// [end-snippet]
