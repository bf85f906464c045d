// docs/cpp-api.md, "One planner, many plans": one World and one HybridAStar serve every request; building them per
// request gives the same paths, only slower. The times are printed, never checked (they depend on the machine);
// the checks are on the results. A failed check exits 1 with a message.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "quadsteer/plan/planner.hpp"

#include "check.hpp"

using namespace quadsteer;

namespace {

using example::check;

using example::ms_since;

/// A 60 m × 40 m warehouse at 0.05 m (1200 × 800 cells): racks 1 m × 8 m, an aisle of 3 m between them.
MapSpec warehouse() {
  MapSpec map;
  map.width = 60.0;
  map.height = 40.0;
  map.resolution = 0.05;
  for (double x = 4.0; x < 55.0; x += 4.0)
    for (double y = 4.0; y < 30.0; y += 12.0) map.obstacles.push_back(RectObstacle{x, y, 1.0, 8.0});
  return map;
}

/// Short moves, as a robot makes all day: from the foot of one aisle to a spot 6 m up the next one.
std::vector<PlanRequest> moves() {
  std::vector<PlanRequest> requests;
  for (int k = 0; k < 6; ++k) {
    PlanRequest r;
    r.start = {2.5 + 8.0 * k, 2.0, kPi / 2};
    r.goal.pose = {6.5 + 8.0 * k, 8.0, kPi / 2};
    requests.push_back(r);
  }
  return requests;
}

bool same(const PlanResult& a, const PlanResult& b) {
  return a.success == b.success && a.reason == b.reason && a.expansions == b.expansions &&
         a.path.metrics.cost == b.path.metrics.cost && a.path.waypoints.size() == b.path.waypoints.size();
}

}  // namespace

int main() {
  std::cout << std::fixed << std::setprecision(1);
  const MapSpec map = warehouse();
  const RobotParams robot;
  PlannerConfig config;
  const std::vector<PlanRequest> requests = moves();

  // Everything built per request, as plan_scenario does for a one-shot plan:
  std::vector<PlanResult> fresh;
  const Clock::time_point t0 = Clock::now();
  for (const PlanRequest& request : requests) {
    const World world(map, robot);
    const HybridAStar planner(world, config);
    fresh.push_back(planner.plan(request));
  }
  const double fresh_ms = ms_since(t0);

  const Clock::time_point t1 = Clock::now();
  // [snippet:reuse]
  const World world(map, robot);             // the occupancy grid, distance field and footprint tables
  const HybridAStar planner(world, config);  // the motion primitives and the heuristic's grid
  // [end-snippet]
  const double setup_ms = ms_since(t1);

  // [snippet:reuse-plan]
  std::vector<PlanResult> results;
  for (const PlanRequest& request : requests) results.push_back(planner.plan(request));
  // [end-snippet]
  const double reused_ms = ms_since(t1);

  double planning_ms = 0.0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    check(results[i].success, "request " + std::to_string(i) + " plans");
    check(same(results[i], fresh[i]), "request " + std::to_string(i) + ": a reused planner gives the same result");
    planning_ms += results[i].time_ms;
  }
  // Planning again with the same planner gives the same result: plan() leaves nothing behind.
  check(same(planner.plan(requests[0]), results[0]), "a repeated request repeats its result");

  std::cout << requests.size() << " plans on a " << world.map().cols() << " x " << world.map().rows()
            << " cell map: built per plan " << fresh_ms << " ms, one world and planner " << reused_ms
            << " ms (set-up " << setup_ms << " ms once, plans " << planning_ms << " ms)\n";
  return 0;
}
