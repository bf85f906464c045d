// docs/cpp-api.md, "When planning fails": every FailureReason a caller can provoke, and every exception the
// constructors and plan() throw, each triggered here and checked. A failed check exits 1 with a message.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>

#include "quadsteer/plan/planner.hpp"

#include "check.hpp"

using namespace quadsteer;

namespace {

using example::check;

/// Runs `f`, which must throw E with a what() containing `text`.
template <typename E, typename F>
void expect_throw(F f, const std::string& text, const std::string& what) {
  try {
    f();
  } catch (const E& e) {
    std::cout << what << ": " << e.what() << '\n';
    check(std::string(e.what()).find(text) != std::string::npos, what + ": message \"" + e.what() + "\"");
    return;
  } catch (const std::exception& e) {
    check(false, what + ": threw the wrong type: " + e.what());
  }
  check(false, what + ": did not throw");
}

}  // namespace

int main() {
  // [snippet:failure-world]
  // A 10 m × 6 m room with a block at the bottom and a closed box of walls on the right.
  MapSpec map;
  map.width = 10.0;
  map.height = 6.0;
  map.obstacles = {RectObstacle{3.0, 0.0, 0.5, 2.0},                                     // a block
                   RectObstacle{6.5, 1.5, 3.0, 0.2}, RectObstacle{6.5, 4.3, 3.0, 0.2},   // the box: bottom, top,
                   RectObstacle{6.5, 1.5, 0.2, 3.0}, RectObstacle{9.3, 1.5, 0.2, 3.0}};  // left, right
  const World world(map, RobotParams{});
  const HybridAStar planner(world, PlannerConfig{});
  PlanRequest base;  // plans: 4 m straight ahead
  base.start = {1.0, 4.0, 0.0};
  base.goal.pose = {5.0, 4.0, 0.0};
  // [end-snippet]
  check(planner.plan(base).success, "the base request plans");

  // [snippet:failure-reason]
  PlanRequest request = base;
  request.start = {3.2, 1.0, 0.0};  // on the block
  const PlanResult result = planner.plan(request);
  if (!result.success) {
    std::cout << "failed: " << reason_name(result.reason) << '\n';  // "start_in_collision"
    if (result.reason == FailureReason::budget_exhausted)
      std::cout << "stopped by " << stop_name(result.stopped_by()) << ": " << result.message << '\n';
  }
  // [end-snippet]
  check(!result.success && result.reason == FailureReason::start_in_collision, "start on the block");
  check(result.expansions == 0 && result.path.waypoints.empty(), "rejected before any search, no path");

  auto reason_of = [&](const PlanRequest& r) { return planner.plan(r).reason; };
  PlanRequest goal_blocked = base;
  goal_blocked.goal.pose = {3.2, 1.0, 0.0};
  check(reason_of(goal_blocked) == FailureReason::goal_in_collision, "goal on the block");
  PlanRequest outside = base;
  outside.start = {0.2, 4.0, 0.0};  // the centre is in the map, the 1 m long body is not
  check(reason_of(outside) == FailureReason::out_of_map, "start footprint across the map's edge");

  // [snippet:no-path]
  PlanRequest boxed_in = base;
  boxed_in.goal.pose = {8.0, 3.0, 0.0};  // free, but inside the closed box
  const PlanResult unreachable = planner.plan(boxed_in);  // no_path: every reachable node was searched

  PlannerConfig tight;
  tight.max_expansions = 20;  // nodes per search
  const HybridAStar hurried(world, tight);
  PlanRequest far = base;
  far.start = {1.0, 1.0, 0.0};
  far.goal.pose = {5.0, 1.0, kPi};  // behind the block, turned around
  const PlanResult hurried_result = hurried.plan(far);  // budget_exhausted, stopped_by() == StopCause::expansions
  // [end-snippet]
  std::cout << "boxed in: " << reason_name(unreachable.reason) << " after " << unreachable.expansions
            << " expansions; 20 expansions: " << reason_name(hurried_result.reason) << ", stopped by "
            << stop_name(hurried_result.stopped_by()) << '\n';
  check(unreachable.reason == FailureReason::no_path, "goal in the closed box: no_path");
  check(hurried_result.reason == FailureReason::budget_exhausted && hurried_result.stopped_by() == StopCause::expansions,
        "20 expansions: budget_exhausted, stopped by expansions");
  const PlanResult patient = planner.plan(far);
  std::cout << "with the default budget: " << reason_name(patient.reason) << ", first path after "
            << patient.first_expansions << " expansions\n";
  check(patient.success, "with the default budget the same request plans");

  // The time limit counts from `started` (the default: the call). Started 2 s ago with 1 s allowed, the plan is
  // out of time before it begins: a failed result, never an exception. (Only the time limit depends on the
  // machine's speed; here it cannot.)
  const PlanResult late = planner.plan(base, Clock::now() - std::chrono::seconds(2));
  PlannerConfig one_second;
  one_second.time_limit_ms = 1000.0;
  const PlanResult late_1s = HybridAStar(world, one_second).plan(base, Clock::now() - std::chrono::seconds(2));
  std::cout << "late: " << reason_name(late_1s.reason) << ", " << late_1s.message << '\n';
  check(late.success, "5 s allowed, 2 s gone: still plans");
  check(late_1s.reason == FailureReason::budget_exhausted && late_1s.stopped_by() == StopCause::time,
        "1 s allowed, 2 s gone: budget_exhausted, stopped by time");

  // [snippet:exceptions]
  RobotParams robot;
  robot.max_steer = deg_to_rad(89.0);  // outside limits::kMaxSteerDeg, 1° to 85°
  try {
    const World bad(map, robot);
  } catch (const std::invalid_argument& e) {
    std::cout << e.what() << '\n';  // "robot.max_steer [rad]: must be from 0.0174… to 1.48…, got 1.55…"
  }
  // [end-snippet]
  expect_throw<std::invalid_argument>([&] { const World bad(map, robot); }, "robot.max_steer [rad]: must be from",
                                      "World, robot outside limits.hpp");
  MapSpec empty = map;
  empty.resolution = 0.0;
  expect_throw<std::invalid_argument>([&] { const World bad(empty, RobotParams{}); }, "map.resolution: must be from",
                                      "World, map outside limits.hpp");
  PlannerConfig no_modes;
  no_modes.modes.clear();
  expect_throw<std::invalid_argument>([&] { const HybridAStar bad(world, no_modes); },
                                      "planner.modes: must enable at least one mode", "HybridAStar, no modes");
  PlannerConfig fine;
  fine.xy_resolution = 0.5;  // coarser than the 0.2 m search step
  expect_throw<std::invalid_argument>([&] { const HybridAStar bad(world, fine); }, "planner.xy_resolution:",
                                      "HybridAStar, cells too coarse for the step");
  PlannerConfig zero_time;
  zero_time.time_limit_ms = 0.0;
  expect_throw<std::invalid_argument>([&] { const HybridAStar bad(world, zero_time); }, "planner.time_limit_ms",
                                      "HybridAStar, time limit out of range");
  PlanRequest spin_start = base;
  spin_start.start_mode = Mode::spin;  // not among the default modes
  expect_throw<std::invalid_argument>([&] { planner.plan(spin_start); }, "start.mode: 'spin' is not enabled",
                                      "plan(), start mode not enabled");
  PlanRequest spin_goal = base;
  spin_goal.goal.mode = Mode::spin;
  expect_throw<std::invalid_argument>([&] { planner.plan(spin_goal); }, "goal.mode: 'spin' is not enabled",
                                      "plan(), goal mode not enabled");

  // [snippet:deadline]
  // Building a large world takes time too: give the constructors a Deadline and they throw TimeLimitReached when it
  // passes (plan() and plan_scenario catch it and return budget_exhausted instead).
  const Deadline deadline = Deadline::after(Clock::now(), 200.0);  // [ms]
  try {
    const World world_in_time(map, RobotParams{}, deadline);
    const HybridAStar planner_in_time(world_in_time, PlannerConfig{}, deadline);
  } catch (const TimeLimitReached& e) {
    std::cout << "out of time while " << e.what() << '\n';
  }
  // [end-snippet]
  const Deadline gone = Deadline::after(Clock::now() - std::chrono::seconds(1), 1.0);
  expect_throw<TimeLimitReached>([&] { const World w(map, RobotParams{}, gone); }, "", "World, deadline passed");
  expect_throw<TimeLimitReached>([&] { const HybridAStar p(world, PlannerConfig{}, gone); }, "",
                                 "HybridAStar, deadline passed");
  return 0;
}
