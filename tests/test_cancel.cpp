// PlanRequest::cancel, the check the browser's worker uses to stop a superseded plan in place (docs/planner.md,
// "Cancelling a plan"): asked about every 16 expansions and between chunks of the other long phases, it ends the
// plan with FailureReason::cancelled; a check that never fires changes nothing.
#include <gtest/gtest.h>

#include <string>

#include "quadsteer/io/scenario_json.hpp"
#include "quadsteer/plan/planner.hpp"

namespace quadsteer {
namespace {

Scenario paper_scenario(const std::string& name) {
  return io::load_scenario_file(std::string(QUADSTEER_SOURCE_DIR) + "/scenarios/" + name + ".json").scenario;
}

struct Planned {
  PlanResult result;
  int checks = 0;  ///< how often the cancel check was asked
};

/// Plans env1-s3 (thousands of expansions) with a check that fires on its `fire_at`-th call (0: never).
Planned plan_with_check(int fire_at) {
  const Scenario s = paper_scenario("env1-s3");
  const World world(s.map, s.robot);
  const HybridAStar planner(world, planner_config(s));
  PlanRequest request = plan_request(s);
  Planned out;
  request.cancel = [&out, fire_at] { return ++out.checks == fire_at; };
  out.result = planner.plan(request);
  return out;
}

TEST(Cancel, ACheckThatNeverFiresChangesNothing) {
  const Scenario s = paper_scenario("env1-s3");
  const World world(s.map, s.robot);
  const HybridAStar planner(world, planner_config(s));
  const PlanResult plain = planner.plan(plan_request(s));
  const Planned checked = plan_with_check(0);
  ASSERT_TRUE(plain.success);
  ASSERT_TRUE(checked.result.success);
  EXPECT_EQ(checked.result.expansions, plain.expansions);
  EXPECT_EQ(checked.result.path.metrics.cost, plain.path.metrics.cost);
  EXPECT_EQ(checked.result.path.elements.size(), plain.path.elements.size());
  // the search asks once per 16 budget checks, so a plan of E expansions asks about E / 16 times (plus the set-up's)
  EXPECT_GE(checked.checks, plain.expansions / 16 - 2);
}

TEST(Cancel, TheFirstCheckThatFiresEndsThePlanAsCancelled) {
  const int total = plan_with_check(0).checks;
  ASSERT_GT(total, 40);
  for (const int fire_at : {1, 2, total / 2, total}) {
    const Planned p = plan_with_check(fire_at);
    EXPECT_FALSE(p.result.success) << fire_at;
    EXPECT_EQ(p.result.reason, FailureReason::cancelled) << fire_at;
    EXPECT_EQ(p.result.stopped_by(), StopCause::cancelled) << fire_at;
    EXPECT_EQ(reason_name(p.result.reason), "cancelled");
    EXPECT_EQ(stop_name(p.result.stopped_by()), "cancelled");
    // it stops at the check that fired: not one more is asked
    EXPECT_EQ(p.checks, fire_at);
    EXPECT_TRUE(p.result.path.elements.empty());
  }
}

TEST(Cancel, ScenarioPlannerReturnsTheCancelWithoutFallingBackToTheTrueFootprint) {
  Scenario s = paper_scenario("env2-s1");
  s.planner.clearance = 0.03;
  const ScenarioPlanner planners(s);
  PlanRequest request = plan_request(s);
  int checks = 0;
  request.cancel = [&checks] { return ++checks >= 3; };
  const PlanResult r = planners.plan(request, Clock::now(), std::nullopt);
  EXPECT_EQ(r.reason, FailureReason::cancelled);
  EXPECT_EQ(checks, 3);  // the grown world's plan stopped; the true world's was never started
}

}  // namespace
}  // namespace quadsteer
