// quadsteer check: parse and validate a scenario, and report whether its start and goal are free.
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "quadsteer/plan/planner.hpp"
#include "quadsteer/world/world.hpp"

namespace quadsteer::cli {

namespace {

void print_pose(const char* label, const Pose& p, bool any_heading, const char* mode, const char* state) {
  char heading[32] = "any heading";
  if (!any_heading) std::snprintf(heading, sizeof heading, "%.4f rad", p.theta);
  std::printf("  %-5s (%.3f, %.3f, %s)%s%s: %s\n", label, p.x, p.y, heading, mode[0] ? " " : "", mode, state);
}

/// The goal's state as the planner sees it (goal_footprint): a region whose centre collides can still be reached.
const char* goal_state(GoalFootprint footprint, const GoalTolerance& tolerance) {
  if (footprint == GoalFootprint::free) return "free";
  if (tolerance.xy > 0) return "free nowhere at its centre (a region: a path may still end elsewhere in it)";
  return footprint == GoalFootprint::outside ? "OUTSIDE THE MAP" : "IN COLLISION";
}

int run_check(const Args& args) {
  int status = kExitOk;
  for (const std::string& path : args.positional) {
    const io::ScenarioLoad load = load_scenario_reporting_warnings(path);
    const Scenario& s = load.scenario;
    const World world(s.map, s.robot);
    const GridMap& map = world.map();
    // Named as plan names it: a start sticking out of the map is out_of_map there, not a collision.
    const bool start_inside = world.footprint().inside_map(s.start);
    const char* start_state = !start_inside ? "OUTSIDE THE MAP" : world.footprint().is_free(s.start) ? "free" : "IN COLLISION";
    const PlanRequest request = plan_request(s);
    const GoalFootprint goal = goal_footprint(world.footprint(), request.goal);
    std::printf("%s: %s\n", path.c_str(), s.name.c_str());
    std::printf("  map   %d x %d cells (%.2f m x %.2f m at %.3f m), %zu %s\n", map.cols(), map.rows(), map.width(),
                map.height(), map.resolution(), s.map.obstacles.size(), s.map.obstacles.size() == 1 ? "obstacle" : "obstacles");
    print_pose("start", s.start, false, std::string(mode_name(s.start_mode)).c_str(), start_state);
    print_pose("goal", s.goal, s.goal_tolerance.any_heading, s.goal_mode ? std::string(mode_name(*s.goal_mode)).c_str() : "",
               goal_state(goal, s.goal_tolerance));
    if (endpoint_failure(world.footprint(), request)) status = kExitNoSolution;
  }
  std::fflush(stdout);
  return status;
}

}  // namespace

Command check_command() {
  return {{"check", "quadsteer check SCENARIO.json [SCENARIO.json …]",
           "Parse and validate scenarios; print the map size in cells, the obstacle count, and whether the\n"
           "start and goal footprints are free (the goal at any heading it accepts). Exit 0 when every file is\n"
           "valid and the planner can start on it, 3 when a start or goal footprint is in collision or outside\n"
           "the map (as the planner reports it), 2 on bad input.",
           {}, 1, -1},
          run_check};
}

}  // namespace quadsteer::cli
