// Refinement (refine/refinement.hpp): closed forms on hand-built paths, and on random problems it never raises the
// cost and keeps every independent check.
#include <gtest/gtest.h>

#include <cmath>
#include <variant>

#include "budgeted_scenario.hpp"
#include "planner_checks.hpp"
#include "quadsteer/plan/planner.hpp"
#include "quadsteer/refine/refinement.hpp"
#include "quadsteer/tools/random_problems.hpp"

namespace quadsteer {
namespace {

struct Refined {
  Path before, after;
  RefinementReport report;
};

Refined refine_elements(const World& world, const Pose& start, Mode start_mode, std::vector<PathElement> elements,
                        const std::vector<Mode>& modes) {
  const CostWeights weights;
  const CostModel cost(weights, world.robot());
  const ModalConnector curves(world.robot(), weights);
  Refined r;
  r.before = make_path(start, start_mode, std::move(elements), world.robot(), cost);
  r.after = refine_path(r.before, world, curves, cost, std::nullopt, RefinementOptions{modes}, r.report);
  return r;
}

// Steps at full lock left, right, right, left return to the heading and the line they started on (a mirror-symmetric
// S and its mirror image): the cheapest way between the ends is the straight line, which costs its length and
// nothing else.
TEST(Refinement, ZigZagBecomesTheStraightLine) {
  const World world(testing::empty_map(20, 10), RobotParams{});
  const Robot& robot = world.robot();
  const double phi = robot.params().max_steer, step = robot.step_length();
  const Pose start{2.0, 5.0, 0.0};
  std::vector<PathElement> elements;
  Pose at = start;
  for (int k = 0; k < 16; ++k) {
    const double steer = (k % 4 == 0 || k % 4 == 3) ? phi : -phi;
    const MotionPiece piece = MotionPiece::steered(robot, Mode::ackermann, at, 1, steer, step);
    elements.push_back(piece);
    at = piece.end();
  }
  ASSERT_NEAR(at.y, start.y, 1e-12);
  ASSERT_NEAR(at.theta, 0.0, 1e-12);
  const double distance = at.x - start.x;
  const Refined r = refine_elements(world, start, Mode::ackermann, elements, {Mode::ackermann});
  EXPECT_GT(r.before.metrics.cost, distance + 16 * phi);  // every step steers at φmax: C_steer·φmax each
  EXPECT_NEAR(r.after.metrics.cost, distance, 1e-9);
  EXPECT_GE(r.after.metrics.cost, distance - 1e-12);  // nothing is shorter than the straight line
  EXPECT_NEAR(r.after.metrics.cost_terms.steer, 0.0, 1e-9);
  EXPECT_EQ(r.report.replaced, 1);
  EXPECT_EQ(r.report.cost_before, r.before.metrics.cost);
  EXPECT_EQ(r.report.cost_after, r.after.metrics.cost);
  const Pose end = std::get<MotionPiece>(r.after.elements.back()).end();
  EXPECT_NEAR(end.x, at.x, 1e-9);
  EXPECT_NEAR(end.y, at.y, 1e-9);
}

// A switch into parallel to drive straight ahead and back into Ackermann buys nothing: the straight line in the start
// mode costs its length, with no switch.
TEST(Refinement, SwitchesThatBuyNothingAreRemoved) {
  const World world(testing::empty_map(20, 10), RobotParams{});
  const Pose start{2.0, 5.0, 0.0};
  const MotionPiece sideways_free = MotionPiece::parallel(start, 0.0, 0.0, 2.0);
  const Pose middle = sideways_free.end();
  const MotionPiece ahead = MotionPiece::steered(world.robot(), Mode::ackermann, middle, 1, 0.0, 1.0);
  const std::vector<PathElement> elements{ModeSwitch{start, Mode::ackermann, Mode::parallel}, sideways_free,
                                          ModeSwitch{middle, Mode::parallel, Mode::ackermann}, ahead};
  const Refined r = refine_elements(world, start, Mode::ackermann, elements,
                                    {Mode::ackermann, Mode::lateral, Mode::parallel});
  ASSERT_EQ(r.before.metrics.switches, 2);
  const Robot& robot = world.robot();
  EXPECT_NEAR(r.before.metrics.cost, 3.0 + robot.switch_cost(true) + robot.switch_cost(false), 1e-9);
  EXPECT_EQ(r.after.metrics.switches, 0);
  EXPECT_NEAR(r.after.metrics.cost, 3.0, 1e-9);
  EXPECT_EQ(r.report.switches_before, 2);
  EXPECT_EQ(r.report.switches_after, 0);
}

// A path that is already the cheapest curve between its ends is left as it is.
TEST(Refinement, TheCheapestCurveStaysAsItIs) {
  const World world(testing::empty_map(20, 10), RobotParams{});
  const Pose start{2.0, 5.0, 0.0};
  const MotionPiece straight = MotionPiece::steered(world.robot(), Mode::ackermann, start, 1, 0.0, 4.0);
  const Refined r = refine_elements(world, start, Mode::ackermann, {straight}, {Mode::ackermann, Mode::parallel});
  EXPECT_EQ(r.after.elements.size(), 1u);
  EXPECT_EQ(r.after.metrics.cost, r.before.metrics.cost);
  EXPECT_EQ(r.report.replaced, 0);
  EXPECT_EQ(r.report.passes, 1);
}

TEST(Refinement, StopsAtTheDeadline) {
  const World world(testing::empty_map(20, 10), RobotParams{});
  const CostWeights weights;
  const CostModel cost(weights, world.robot());
  const ModalConnector curves(world.robot(), weights);
  const Path path = make_path({2, 5, 0}, Mode::ackermann,
                              {MotionPiece::steered(world.robot(), Mode::ackermann, {2, 5, 0}, 1, 0.0, 1.0)},
                              world.robot(), cost);
  RefinementReport report;
  const Deadline passed = Deadline::after(Clock::now() - std::chrono::seconds(1), 1.0);
  EXPECT_THROW(refine_path(path, world, curves, cost, std::nullopt, RefinementOptions{{Mode::ackermann}}, report, passed),
               TimeLimitReached);
}

// On random problems of every kind: the refined plan never costs more than the searched one, passes the independent
// checks, starts and ends where the searched one does, and single-mode plans are left unrefined (they are the baseline
// the multi-modal plan is never costlier than).
TEST(Refinement, NeverRaisesTheCostOnRandomProblems) {
  int lowered = 0, planned = 0;
  for (int index = 0; index < 24; ++index) {
    Scenario s = random_problem(3, index);
    SCOPED_TRACE(s.name);
    if (index % 2) s.planner.modes.push_back(Mode::spin);  // and the curve-and-spin jumps
    s.planner.time_limit_ms = testing::kNoTimeLimitMs;  // expansion budgets only: the same result on every machine
    s.planner.max_expansions = 20000;
    const World world(s.map, s.robot);
    const PlanResult refined = HybridAStar(world, s.planner).plan(plan_request(s));
    Scenario plain = s;
    plain.planner.refine = false;
    const PlanResult searched = HybridAStar(world, plain.planner).plan(plan_request(plain));
    ASSERT_EQ(refined.success, searched.success) << s.name;
    if (!refined.success) continue;
    ++planned;
    testing::expect_valid_path(s, refined, s.planner);
    EXPECT_TRUE(refined.refinement.ran) << s.name;
    EXPECT_FALSE(searched.refinement.ran) << s.name;
    EXPECT_EQ(refined.refinement.cost_before, searched.path.metrics.cost) << s.name;
    EXPECT_LE(refined.path.metrics.cost, searched.path.metrics.cost) << s.name;
    EXPECT_EQ(refined.refinement.cost_after, refined.path.metrics.cost) << s.name;
    EXPECT_EQ(refined.refinement.replaced > 0, refined.path.metrics.cost < searched.path.metrics.cost) << s.name;
    if (refined.path.metrics.cost < searched.path.metrics.cost) ++lowered;
    // never two switches in a row: they would only reset the cost model's junction terms
    for (std::size_t i = 1; i < refined.path.elements.size(); ++i)
      EXPECT_FALSE(std::holds_alternative<ModeSwitch>(refined.path.elements[i]) &&
                   std::holds_alternative<ModeSwitch>(refined.path.elements[i - 1]))
          << "element " << i;

    Scenario alone = s;
    alone.planner.modes = {s.start_mode};
    alone.goal_mode.reset();
    const PlanResult single = HybridAStar(world, alone.planner).plan(plan_request(alone));
    EXPECT_FALSE(single.refinement.ran) << s.name;
    if (single.success) {
      EXPECT_LE(refined.path.metrics.cost, single.path.metrics.cost) << s.name;
    }
  }
  EXPECT_GE(planned, 18);
  EXPECT_GE(lowered, planned / 4);  // the sweep's 240 problems: 157 lowered by more than 1 %
}

}  // namespace
}  // namespace quadsteer
