// quadsteer check: parse and validate a scenario, and report whether its start and goal are free.
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "quadsteer/world.hpp"

namespace quadsteer::cli {

namespace {

void print_pose(const char* label, const Pose& p, const char* mode, bool free) {
  std::printf("  %-5s (%.3f, %.3f, %.4f rad)%s%s: %s\n", label, p.x, p.y, p.theta, mode[0] ? " " : "", mode,
              free ? "free" : "IN COLLISION");
}

int run_check(const Args& args) {
  int status = kExitOk;
  for (const std::string& path : args.positional) {
    const io::ScenarioLoad load = load_scenario_reporting_warnings(path);
    const Scenario& s = load.scenario;
    const World world(s.map, s.robot);
    const GridMap& map = world.map();
    const bool start_free = world.footprint().is_free(s.start);
    const bool goal_free = world.footprint().is_free(s.goal);
    std::printf("%s: %s\n", path.c_str(), s.name.c_str());
    std::printf("  map   %d x %d cells (%.2f m x %.2f m at %.3f m), %zu obstacles\n", map.cols(), map.rows(),
                map.width(), map.height(), map.resolution(), s.map.obstacles.size());
    print_pose("start", s.start, std::string(mode_name(s.start_mode)).c_str(), start_free);
    print_pose("goal", s.goal, s.goal_mode ? std::string(mode_name(*s.goal_mode)).c_str() : "", goal_free);
    if (!start_free || !goal_free) status = kExitNoSolution;
  }
  std::fflush(stdout);
  return status;
}

}  // namespace

Command check_command() {
  return {{"check", "quadsteer check SCENARIO.json [SCENARIO.json …]",
           "Parse and validate scenarios; print the map size in cells, the obstacle count, and whether the\n"
           "start and goal footprints are free. Exit 0 when every file is valid and its start and goal are\n"
           "free, 3 when a start or goal footprint is in collision, 2 on bad input.",
           {}, 1, -1},
          run_check};
}

}  // namespace quadsteer::cli
