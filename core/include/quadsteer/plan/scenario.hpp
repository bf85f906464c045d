// A planning problem as plain data: the world description, start and goal, robot and planner settings.
// Parsed from JSON by io/scenario_json.hpp; the core itself never reads files.
#pragma once

#include <optional>
#include <string>

#include "quadsteer/kinematics/robot.hpp"
#include "quadsteer/path/goal.hpp"
#include "quadsteer/search/planner_config.hpp"
#include "quadsteer/trajectory/trajectory.hpp"
#include "quadsteer/world/grid_map.hpp"

namespace quadsteer {

struct Scenario {
  std::string name;
  std::string description;
  MapSpec map;
  Pose start;
  Mode start_mode = Mode::ackermann;
  Pose goal;                      ///< goal.theta is unused when goal_tolerance.any_heading
  std::optional<Mode> goal_mode;  ///< free when absent
  GoalTolerance goal_tolerance;   ///< exact by default
  RobotParams robot;
  PlannerConfig planner;
  trajectory::TrajectoryOptions trajectory;  ///< the back-end's options (plan_scenario)
};

}  // namespace quadsteer
