// What to plan: a start pose and mode and a goal. The search reads it; the plan facade (plan/planner.hpp)
// builds it from a scenario (plan_request).
#pragma once

#include "quadsteer/kinematics/geometry.hpp"
#include "quadsteer/kinematics/robot.hpp"
#include "quadsteer/path/goal.hpp"

namespace quadsteer {

struct PlanRequest {
  Pose start;
  Mode start_mode = Mode::ackermann;
  Goal goal;
  bool record_trace = false;
};

}  // namespace quadsteer
