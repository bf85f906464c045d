// A program that uses quadsteer as an installed library (scripts/test-consumer-cpp.sh builds it through
// find_package, pkg-config and add_subdirectory). Exits 1 with a message on the first failed check.
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "quadsteer/io/result_json.hpp"
#include "quadsteer/io/scenario_json.hpp"
#include "quadsteer/plan/planner.hpp"
#include "quadsteer/version.hpp"
#include "quadsteer/world/world.hpp"

using namespace quadsteer;

namespace consumer {
// old_paths.cpp: the same plan, compiled against the 0.3 header paths only.
PlanResult plan_through_0_3_headers(const World& world, const PlannerConfig& config, const PlanRequest& request);
}

static void check(bool ok, const std::string& what) {
  if (ok) return;
  std::cerr << "consumer: FAILED: " << what << "\n";
  std::exit(1);
}

int main() {
  // A corridor across the robot's heading, 1.1 m of free cells wide (a cell touching a wall is occupied): the
  // 1.0 m × 0.62 m body can neither drive nor turn in it, so reaching the goal 4 m along it takes a switch to
  // lateral mode (crab steering), then one straight sideways run.
  MapSpec map;
  map.width = 6.0;
  map.height = 6.0;
  map.obstacles = {RectObstacle{0.0, 0.0, 2.4, 6.0}, RectObstacle{3.6, 0.0, 2.4, 6.0}, CircleObstacle{3.0, 0.1, 0.05}};
  const World world(map, RobotParams{});
  PlannerConfig config;
  config.modes = {Mode::ackermann, Mode::lateral};
  const PlanRequest request{Pose{3.0, 5.0, 0.0}, Mode::ackermann, Goal{Pose{3.0, 1.0, 0.0}, {}, {}}};

  const PlanResult result = HybridAStar(world, config).plan(request);
  check(result.success, "the corridor plan succeeds (" + std::string(reason_name(result.reason)) + ")");
  const Pose end = result.path.waypoints.back().pose;
  check(std::hypot(end.x - 3.0, end.y - 1.0) <= kGoalPositionSlack && std::fabs(end.theta) <= kGoalHeadingSlack,
        "the path ends at the goal pose");
  check(result.path.metrics.switches == 1 && result.path.segments.back().mode == Mode::lateral,
        "the path switches to lateral mode once");
  bool straight = std::fabs(result.path.metrics.length - 4.0) < 1e-9;
  for (const Waypoint& w : result.path.waypoints) straight = straight && std::fabs(w.pose.x - 3.0) < 1e-9;
  check(straight, "the path is the straight 4 m run along the corridor");

  const PlanResult old_paths = consumer::plan_through_0_3_headers(world, config, request);
  check(old_paths.success && old_paths.path.metrics.cost == result.path.metrics.cost &&
            old_paths.path.waypoints.size() == result.path.waypoints.size(),
        "the 0.3 header paths still compile and plan the same path");

  config.modes = {Mode::ackermann};
  const PlanResult baseline = HybridAStar(world, config).plan(request);
  check(!baseline.success && baseline.reason == FailureReason::no_path, "Ackermann steering alone finds no path");

  // The io library: a scenario from JSON text with a goal region, planned, and its result as JSON.
  const io::ScenarioLoad load = io::parse_scenario(R"({"map": {"width": 10, "height": 5},
      "start": {"x": 1, "y": 1, "theta": 0}, "goal": {"x": 9, "y": 4, "theta": null, "tolerance": {"xy": 0.5}}})",
                                                   "inline.json", ".");
  const PlanResult region = plan_scenario(load.scenario);
  const Pose last = region.path.waypoints.back().pose;
  check(region.success && std::hypot(last.x - 9.0, last.y - 4.0) <= 0.5 + kGoalPositionSlack,
        "the scenario's path ends in its goal region");
  const nlohmann::json json = io::plan_result_to_json(region, load.scenario);
  check(json.at("success") == true && json.at("waypoints").size() == region.path.waypoints.size(),
        "the result JSON reports the path");

  std::cout << "consumer: quadsteer " << QUADSTEER_VERSION_STRING << ": corridor path " << result.path.metrics.length
            << " m with " << result.path.metrics.switches << " switch, region path " << region.path.metrics.length
            << " m, the same through the 0.3 header paths: every check passed\n";
}
