// What to plan: a start pose and mode and a goal. The search reads it; the plan facade (plan/planner.hpp)
// builds it from a scenario (plan_request).
#pragma once

#include "quadsteer/common/deadline.hpp"

#include "quadsteer/kinematics/geometry.hpp"
#include "quadsteer/kinematics/robot.hpp"
#include "quadsteer/path/goal.hpp"

namespace quadsteer {

struct PlanRequest {
  Pose start;
  Mode start_mode = Mode::ackermann;
  Goal goal;
  bool record_trace = false;
  /// Asked about every 16 expansions and between chunks of the other long phases: once it answers true the plan
  /// stops and returns FailureReason::cancelled (empty: never).
  CancelCheck cancel = {};  // (initialised: brace-initialising a request without it stays warning-free)
};

}  // namespace quadsteer
