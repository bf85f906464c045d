// The multi-modal Hybrid A*: success and failure cases, path validity checked independently (exact
// obstacle geometry, kinematics between waypoints, cost re-evaluated from the dense waypoints), the paper's
// six scenarios, and properties of the heuristic.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "budgeted_scenario.hpp"
#include "planner_checks.hpp"
#include "quadsteer/io/scenario_json.hpp"
#include "quadsteer/plan/planner.hpp"
#include "quadsteer/search/heuristic.hpp"

using namespace quadsteer;
using namespace quadsteer::testing;

namespace {

PlanResult plan_in(const World& world, PlannerConfig cfg, const Pose& start, const Pose& goal,
                   std::optional<Mode> goal_mode = std::nullopt) {
  HybridAStar planner(world, cfg);
  return planner.plan({start, cfg.modes.front(), Goal{goal, goal_mode, {}}, false});
}

PlannerConfig baseline_config(PlannerConfig cfg = {}) {
  cfg.modes = {Mode::ackermann};
  return cfg;
}

Scenario scenario_on(MapSpec map, Pose start, Pose goal, std::vector<Mode> modes) {
  Scenario s;
  s.name = "inline";
  s.map = std::move(map);
  s.start = start;
  s.goal = goal;
  s.planner.modes = std::move(modes);
  s.start_mode = s.planner.modes.front();
  return s;
}

}  // namespace

TEST(Planner, StraightAheadIsTheStraightLine) {
  const Scenario s = scenario_on(empty_map(10, 6), {2, 3, 0}, {8, 3, 0}, {Mode::ackermann, Mode::lateral, Mode::parallel});
  const World world(s.map, s.robot);
  const PlanResult r = plan_in(world, s.planner, s.start, s.goal);
  expect_valid_path(s, r, s.planner);
  EXPECT_NEAR(r.path.metrics.length, 6.0, 1e-9);
  EXPECT_NEAR(r.path.metrics.cost, 6.0, 1e-9);
  EXPECT_EQ(r.path.metrics.switches, 0);
}

TEST(Planner, SidewaysGoalIsReachedLaterallyAndCheaperThanTheBaseline) {
  const Scenario s = scenario_on(empty_map(10, 8), {5, 5, 0}, {5, 3, 0}, {Mode::ackermann, Mode::lateral, Mode::parallel});
  const World world(s.map, s.robot);
  const PlanResult multi = plan_in(world, s.planner, s.start, s.goal);
  const PlanResult base = plan_in(world, baseline_config(s.planner), s.start, s.goal);
  expect_valid_path(s, multi, s.planner);
  expect_valid_path(s, base, baseline_config(s.planner));
  // Switch at the start (0.75) and drive 2 m to the right: the lateral straight line, or parallel.
  EXPECT_NEAR(multi.path.metrics.length, 2.0, 1e-9);
  EXPECT_NEAR(multi.path.metrics.cost, 2.75, 1e-9);
  EXPECT_EQ(multi.path.metrics.switches, 1);
  EXPECT_GT(base.path.metrics.length, 2.0);
  EXPECT_GT(base.path.metrics.cost, multi.path.metrics.cost + 3.0);
}

TEST(Planner, GoalModeIsHonoured) {
  const Scenario s0 = scenario_on(empty_map(10, 6), {2, 3, 0}, {7, 3, 0}, {Mode::ackermann, Mode::lateral, Mode::parallel});
  Scenario s = s0;
  s.goal_mode = Mode::lateral;
  const World world(s.map, s.robot);
  const PlanResult r = plan_in(world, s.planner, s.start, s.goal, s.goal_mode);
  expect_valid_path(s, r, s.planner);
  EXPECT_EQ(r.path.waypoints.back().mode, Mode::lateral);
  EXPECT_NEAR(r.path.metrics.cost, 5.0 + 1.0, 1e-9);  // straight 5 m, then one switch in place
}

TEST(Planner, SpinTurnsInPlaceWhenEnabled) {
  const Scenario s = scenario_on(empty_map(4, 4), {2, 2, 0}, {2, 2, M_PI / 2}, {Mode::ackermann, Mode::spin});
  const World world(s.map, s.robot);
  const PlanResult r = plan_in(world, s.planner, s.start, s.goal);
  expect_valid_path(s, r, s.planner);
  const double arc = M_PI / 2 * std::sqrt(0.68 * 0.68 + 0.52 * 0.52) / 2;
  EXPECT_NEAR(r.path.metrics.length, arc, 1e-9);
  EXPECT_NEAR(r.path.metrics.cost, 0.75 + arc, 1e-9);
}

TEST(Planner, EnclosedGoalFailsWithNoPathWithinTheBudget) {
  MapSpec map = empty_map(8, 6);
  map.obstacles.push_back(RectObstacle{4.5, 1.5, 3.0, 0.2});  // a closed box around (6, 3)
  map.obstacles.push_back(RectObstacle{4.5, 4.3, 3.0, 0.2});
  map.obstacles.push_back(RectObstacle{4.5, 1.5, 0.2, 3.0});
  map.obstacles.push_back(RectObstacle{7.3, 1.5, 0.2, 3.0});
  const Scenario s = scenario_on(map, {2, 3, 0}, {6, 3, 0}, {Mode::ackermann, Mode::lateral, Mode::parallel});
  const World world(s.map, s.robot);
  PlannerConfig cfg = s.planner;
  cfg.xy_resolution = 0.2;
  cfg.theta_bins = 16;
  const PlanResult r = plan_in(world, cfg, s.start, s.goal);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, FailureReason::no_path);
  EXPECT_EQ(r.expansions, 0);  // the 2-D heuristic already proves the goal unreachable
}

TEST(Planner, GoalBehindAGapNarrowerThanTheRobotExhaustsTheOpenList) {
  // A wall across the map with a 0.55 m gap: the robot's centre fits the 2-D grid (clearance 0.275 m is
  // above its keep-out), but the 0.62 m wide body does not, so only an exhaustive search can tell.
  MapSpec map = empty_map(6, 4);
  map.obstacles.push_back(RectObstacle{3.0, 0.0, 0.2, 1.725});
  map.obstacles.push_back(RectObstacle{3.0, 2.275, 0.2, 1.725});
  const Scenario s = scenario_on(map, {1.2, 2, 0}, {5, 2, 0}, {Mode::ackermann, Mode::lateral, Mode::parallel});
  const World world(s.map, s.robot);
  PlannerConfig cfg = s.planner;
  cfg.xy_resolution = 0.2;
  cfg.theta_bins = 24;
  // The search must end by exhausting its nodes, not by the clock: a loaded machine under the sanitizers took
  // more than the default 5 s.
  cfg.time_limit_ms = kNoTimeLimitMs;
  const PlanResult r = plan_in(world, cfg, s.start, s.goal);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, FailureReason::no_path);
  EXPECT_GT(r.expansions, 100);
  EXPECT_LT(r.expansions, cfg.max_expansions);
}

TEST(Planner, InvalidEndpointsFailWithTheirReason) {
  MapSpec map = empty_map(8, 6);
  map.obstacles.push_back(CircleObstacle{6, 3, 0.2});
  const World world(map, RobotParams{});
  const PlannerConfig cfg;
  EXPECT_EQ(plan_in(world, cfg, {2, 3, 0}, {6, 3, 0}).reason, FailureReason::goal_in_collision);
  EXPECT_EQ(plan_in(world, cfg, {6.2, 3.1, 1}, {2, 3, 0}).reason, FailureReason::start_in_collision);
  EXPECT_EQ(plan_in(world, cfg, {2, 3, 0}, {7.8, 3, 0}).reason, FailureReason::out_of_map);
  EXPECT_EQ(plan_in(world, cfg, {-3, 3, 0}, {2, 3, 0}).reason, FailureReason::out_of_map);
}

TEST(Planner, TinyBudgetIsReportedAsExhausted) {
  MapSpec map = empty_map(12, 8);
  map.obstacles.push_back(RectObstacle{6, 0, 0.2, 6.5});
  const World world(map, RobotParams{});
  PlannerConfig cfg;
  cfg.max_expansions = 5;
  const PlanResult r = plan_in(world, cfg, {2, 2, 0}, {10, 2, M_PI});
  EXPECT_EQ(r.reason, FailureReason::budget_exhausted);
  // The budget is per search: the multi-modal search and the Ackermann-only one expand 5 nodes each.
  ASSERT_TRUE(r.single_mode.has_value());
  EXPECT_EQ(r.single_mode->expansions, 5);
  EXPECT_EQ(r.search.expansions, 5);
  EXPECT_EQ(r.expansions, 10);
  EXPECT_EQ(r.stopped_by(), StopCause::expansions);
}

TEST(Planner, SameInputGivesTheSameOutput) {
  MapSpec map = empty_map(12, 8);
  map.obstacles.push_back(RectObstacle{6, 0, 0.2, 6.0});
  const World world(map, RobotParams{});
  const PlannerConfig cfg;
  const PlanResult a = plan_in(world, cfg, {2, 2, 0}, {10, 2, M_PI / 2});
  const PlanResult b = plan_in(world, cfg, {2, 2, 0}, {10, 2, M_PI / 2});
  ASSERT_TRUE(a.success);
  EXPECT_EQ(a.expansions, b.expansions);
  ASSERT_EQ(a.path.waypoints.size(), b.path.waypoints.size());
  for (std::size_t i = 0; i < a.path.waypoints.size(); ++i) {
    EXPECT_EQ(a.path.waypoints[i].pose.x, b.path.waypoints[i].pose.x);
    EXPECT_EQ(a.path.waypoints[i].pose.theta, b.path.waypoints[i].pose.theta);
  }
  EXPECT_EQ(a.path.metrics.cost, b.path.metrics.cost);
}

TEST(Planner, TraceRecordsExpandedNodesWithParentsUpToTheLimit) {
  MapSpec map = empty_map(12, 8);
  map.obstacles.push_back(RectObstacle{6, 0, 0.2, 6.0});
  const World world(map, RobotParams{});
  PlannerConfig cfg;
  cfg.trace_limit = 50;
  HybridAStar planner(world, cfg);
  const PlanResult r = planner.plan({{2, 2, 0}, Mode::ackermann, Goal{{10, 2, M_PI / 2}, std::nullopt, {}}, true});
  ASSERT_TRUE(r.success);
  EXPECT_EQ(r.trace.size(), std::min<std::size_t>(50, r.search.expansions));  // the main search's nodes
  EXPECT_EQ(r.trace.front().parent, -1);
  for (std::size_t i = 1; i < r.trace.size(); ++i) EXPECT_LT(r.trace[i].parent, static_cast<int>(i));
}

TEST(ObstacleDistance, EqualsTheOctileDistanceOnAnEmptyMap) {
  const World world(empty_map(6, 4), RobotParams{});
  const CentreGrid grid(world, 0.1);
  ObstacleDistance d(grid, {0.55, 0.45}, 0.0);  // goal cell (5, 4)
  for (int c = 4; c < 56; c += 7)
    for (int r = 4; r < 36; r += 5) {
      const int dc = std::abs(c - 5), dr = std::abs(r - 4);
      const double octile = 0.1 * (std::max(dc, dr) - std::min(dc, dr)) + 0.1 * std::sqrt(2.0) * std::min(dc, dr);
      EXPECT_NEAR(d({(c + 0.5) * 0.1, (r + 0.5) * 0.1}), octile, 1e-9) << c << "," << r;
    }
}

TEST(ObstacleDistance, ChebyshevCountsADiagonalStepAsOneCell) {
  const World world(empty_map(6, 4), RobotParams{});
  const CentreGrid grid(world, 0.1);
  ObstacleDistance d(grid, {0.55, 0.45}, 0.0, GridMetric::chebyshev);  // goal cell (5, 4)
  for (int c = 4; c < 56; c += 7)
    for (int r = 4; r < 36; r += 5)
      EXPECT_NEAR(d({(c + 0.5) * 0.1, (r + 0.5) * 0.1}), 0.1 * std::max(std::abs(c - 5), std::abs(r - 4)), 1e-9);
}

TEST(ObstacleDistance, FromAGoalRegionIsTheOctileDistanceToItsNearestCell) {
  const World world(empty_map(6, 4), RobotParams{});
  const CentreGrid grid(world, 0.1);
  const Vec2 goal{3.02, 1.97};
  const double radius = 0.5;
  ObstacleDistance d(grid, goal, radius);
  // The sources by the documented rule: cells whose centre lies within the radius plus half a diagonal.
  std::vector<std::pair<int, int>> sources;
  for (int c = 0; c < 60; ++c)
    for (int r = 0; r < 40; ++r)
      if ((Vec2((c + 0.5) * 0.1, (r + 0.5) * 0.1) - goal).norm() <= radius + 0.1 * std::sqrt(2.0) / 2) sources.push_back({c, r});
  ASSERT_GT(sources.size(), 70u);
  for (int c = 6; c < 54; c += 3)  // away from the border, whose cells cannot hold the robot's centre
    for (int r = 6; r < 34; r += 3) {
      double nearest = 1e9;
      for (const auto& [sc, sr] : sources) {
        const int dc = std::abs(c - sc), dr = std::abs(r - sr);
        nearest = std::min(nearest, 0.1 * (std::max(dc, dr) - std::min(dc, dr)) + 0.1 * std::sqrt(2.0) * std::min(dc, dr));
      }
      EXPECT_NEAR(d({(c + 0.5) * 0.1, (r + 0.5) * 0.1}), nearest, 1e-9) << c << "," << r;
    }
}

namespace {

/// A heuristic for `goal` over an empty 30 m map, with everything it refers to kept alive.
struct HeuristicOnEmptyMap {
  explicit HeuristicOnEmptyMap(PlannerConfig cfg, Goal goal_, MapSpec map = empty_map(30, 30))
      : config(std::move(cfg)),
        world(map, RobotParams{}),
        curves(world.robot(), config.weights),
        grid(world, config.xy_resolution),
        goal(goal_),
        distance(grid, goal.pose.position(), goal.tolerance.xy, GridMetric::octile),
        chebyshev(grid, goal.pose.position(), goal.tolerance.xy, GridMetric::chebyshev),
        h(world, config, config.modes, curves, {distance, chebyshev}, goal) {}
  PlannerConfig config;
  World world;
  ModalConnector curves;
  CentreGrid grid;
  Goal goal;
  ObstacleDistance distance;
  ObstacleDistance chebyshev;
  Heuristic h;
};

PlannerConfig every_mode() {
  PlannerConfig cfg;
  cfg.modes = {Mode::ackermann, Mode::lateral, Mode::parallel, Mode::spin};
  return cfg;
}

}  // namespace

TEST(Heuristic, BoundNeverExceedsTheCostOfACurveOfAnyModeToTheGoal) {
  for (const std::vector<Mode>& modes : {std::vector<Mode>{Mode::ackermann}, std::vector<Mode>{Mode::ackermann, Mode::lateral, Mode::parallel},
                                         std::vector<Mode>{Mode::ackermann, Mode::lateral, Mode::parallel, Mode::spin}}) {
    PlannerConfig cfg;
    cfg.modes = modes;
    for (const std::optional<Mode> goal_mode : {std::optional<Mode>{}, std::optional<Mode>{Mode::ackermann}}) {
      HeuristicOnEmptyMap t(cfg, Goal{{15, 15, 0.3}, goal_mode, {}});
      std::mt19937 rng(1);
      std::uniform_real_distribution<double> xy(8, 22), th(-M_PI, M_PI);
      int compared = 0;
      for (int i = 0; i < 1500; ++i) {
        const Pose p{xy(rng), xy(rng), th(rng)};
        for (Mode at : modes)
          for (Mode m : modes) {
            std::vector<ModalCurve> curves;
            t.curves.cheapest(m, p, t.goal.pose, std::nullopt, 0.0, 4, curves);
            for (const ModalCurve& c : curves) {
              double cost = c.cost + (m != at ? t.world.robot().switch_cost(false) : 0.0);
              if (goal_mode && m != *goal_mode) cost += t.world.robot().switch_cost(false);
              EXPECT_LE(t.h(p, at, false).bound, cost + 1e-9) << mode_name(at) << " → " << mode_name(m);
              ++compared;
            }
          }
      }
      EXPECT_GT(compared, 1500);
    }
  }
}

TEST(Heuristic, BoundNeverExceedsThePlannedCostAroundObstacles) {
  // A U-shaped detour: the goal lies 3 m from the start behind a wall, 11 m away along the corridor. The bound
  // must count the detour (the Chebyshev grid distance) and still stay below the cost of every planned path.
  MapSpec map = empty_map(14, 10);
  map.obstacles.push_back(RectObstacle{2.5, 4.8, 11.5, 0.4});  // the wall between the two halves
  PlannerConfig cfg;
  HeuristicOnEmptyMap t(cfg, Goal{{11, 2.5, 0}, std::nullopt, {}}, map);
  const World& world = t.world;
  const Pose start{11, 7.5, M_PI};
  const double bound = t.h(start, Mode::ackermann, true).bound;
  EXPECT_GT(bound, 2 * 8.5 + 2.5 - 1.0) << "the bound should see the detour around the wall";
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(1.5, 12.5), y(5.8, 9.0), th(-M_PI, M_PI);
  int planned = 0;
  for (int i = 0; i < 6; ++i) {
    const Pose from = i == 0 ? start : Pose{x(rng), y(rng), th(rng)};
    if (!world.footprint().is_free(from)) continue;
    const PlanResult r = HybridAStar(world, cfg).plan({from, Mode::ackermann, t.goal, false});
    ASSERT_TRUE(r.success);
    EXPECT_LE(t.h(from, Mode::ackermann, true).bound, r.path.metrics.cost);
    ++planned;
  }
  EXPECT_GE(planned, 4);
}

TEST(Heuristic, BoundCountsTheSteeringAHeadingChangeCosts) {
  // Turning in place by Δθ (no distance to cover): ackermann must drive at least R·Δθ and pay C_steer·φmax per
  // Δs of it, so the bound is R·Δθ·(1 + C_steer·φmax/Δs) — well above the length-only R·Δθ.
  PlannerConfig cfg;
  cfg.modes = {Mode::ackermann};
  HeuristicOnEmptyMap t(cfg, Goal{{15, 15, 1.0}, std::nullopt, {}});
  const double radius = 0.68 / (2 * std::tan(M_PI / 6));
  const double expected = radius * 1.0 * (1 + (M_PI / 6) / 0.2);
  EXPECT_NEAR(t.h({15, 15, 0.0}, Mode::ackermann, false).bound, expected, 1e-9);
  // With spin enabled, turning in place costs the wheels' arc only.
  HeuristicOnEmptyMap s(every_mode(), Goal{{15, 15, 1.0}, std::nullopt, {}});
  EXPECT_NEAR(s.h({15, 15, 0.0}, Mode::spin, false).bound, 1.0 * std::hypot(0.68, 0.52) / 2, 1e-9);
  // Parallel cannot turn: from parallel a switch must come first.
  EXPECT_NEAR(s.h({15, 15, 0.0}, Mode::parallel, false).bound, 1.0 * std::hypot(0.68, 0.52) / 2 + 1.0, 1e-9);
  EXPECT_NEAR(s.h({15, 15, 0.0}, Mode::parallel, true).bound, 1.0 * std::hypot(0.68, 0.52) / 2 + 0.75, 1e-9);
}

TEST(Heuristic, BoundCountsTheReedsSheppManoeuvreOfAModeThatCannotLeave) {
  // A goal 1 m to the left at the same heading: Ackermann alone needs a parallel-parking manoeuvre, about twice as
  // long, which the bound now sees (less 1 cm of slack); with lateral enabled a switch and 1 m may do instead.
  PlannerConfig alone;
  alone.modes = {Mode::ackermann};
  HeuristicOnEmptyMap a(alone, Goal{{15, 16, 0.0}, std::nullopt, {}});
  const double manoeuvre = a.curves.length(Mode::ackermann, {15, 15, 0.0}, {15, 16, 0.0});
  ASSERT_GT(manoeuvre, 1.9);
  EXPECT_NEAR(a.h({15, 15, 0.0}, Mode::ackermann, false).bound, manoeuvre - 0.01, 1e-9);
  PlannerConfig several;
  HeuristicOnEmptyMap m(several, Goal{{15, 16, 0.0}, std::nullopt, {}});
  const double leave = 1.0 + m.world.robot().switch_cost(false);
  EXPECT_NEAR(m.h({15, 15, 0.0}, Mode::ackermann, false).bound, std::min(manoeuvre - 0.01, leave), 1e-9);
  EXPECT_GT(m.h({15, 15, 0.0}, Mode::ackermann, false).bound, 1.9);  // well above the 1 m distance
  // To a goal region the manoeuvre is not needed (the path may end beside the goal): the distance only.
  HeuristicOnEmptyMap r(alone, Goal{{15, 16, 0.0}, std::nullopt, {0.2, 0.0, false}});
  EXPECT_NEAR(r.h({15, 15, 0.0}, Mode::ackermann, false).bound, 0.8, 1e-9);
}

TEST(Heuristic, BoundRespectsGoalRegions) {
  HeuristicOnEmptyMap any(every_mode(), Goal{{15, 15, 0.0}, std::nullopt, {0.0, 0.0, true}});
  EXPECT_NEAR(any.h({12, 15, 2.0}, Mode::ackermann, false).bound, 3.0, 1e-9);  // no heading to reach
  HeuristicOnEmptyMap disc(every_mode(), Goal{{15, 15, 0.0}, std::nullopt, {1.0, 0.0, false}});
  EXPECT_NEAR(disc.h({12, 15, 0.0}, Mode::ackermann, false).bound, 2.0, 1e-9);  // 3 m, less the 1 m tolerance
  EXPECT_NEAR(disc.h({15.5, 15, 0.0}, Mode::parallel, false).bound, 0.0, 1e-12);  // inside already
  HeuristicOnEmptyMap arc(every_mode(), Goal{{15, 15, 0.0}, std::nullopt, {0.0, deg_to_rad(10), false}});
  EXPECT_NEAR(arc.h({15, 15, deg_to_rad(10)}, Mode::parallel, false).bound, 0.0, 1e-12);  // at the region's edge
}

TEST(Heuristic, PaperOrdersByTheShortestCurveOfTheCheapestModePlusItsSwitch) {
  PlannerConfig cfg;
  HeuristicOnEmptyMap t(cfg, Goal{{15, 15, 0.0}, std::nullopt, {}});
  // 3 m straight to the left with the same heading: lateral reverses 3 m, parallel translates 3 m, and
  // ackermann needs a parallel-parking Reeds–Shepp path (R = 0.589 m).
  const Pose p{15, 12, 0.0};
  const double rs_ackermann = rs::ReedsShepp(0.68 / (2 * std::tan(M_PI / 6))).distance(p, t.goal.pose);
  EXPECT_GT(rs_ackermann, 3.0);
  EXPECT_NEAR(t.h(p, Mode::ackermann, false).order, std::min(rs_ackermann, 3.0 + 1.0), 1e-9);
  EXPECT_NEAR(t.h(p, Mode::parallel, false).order, 3.0, 1e-9);
  EXPECT_NEAR(t.h(p, Mode::lateral, false).order, 3.0, 1e-9);
  // At the start a switch costs 0.75.
  EXPECT_NEAR(t.h(p, Mode::ackermann, true).order, std::min(rs_ackermann, 3.0 + 0.75), 1e-9);
  // Turned by 90°, parallel is out (heading) and lateral must turn.
  const Pose q{15, 12, M_PI / 2};
  EXPECT_NEAR(t.h(q, Mode::lateral, false).order,
              std::min(rs::ReedsShepp(0.52 / (2 * std::tan(M_PI / 6))).distance({q.x, q.y, q.theta - M_PI / 2},
                                                                                {15, 15, -M_PI / 2}),
                       1.0 + rs::ReedsShepp(0.68 / (2 * std::tan(M_PI / 6))).distance(q, t.goal.pose)),
              1e-9);
}

TEST(Heuristic, CostOrdersByTheCheapestCurvesCost) {
  PlannerConfig cfg;
  cfg.heuristic = HeuristicKind::cost;
  HeuristicOnEmptyMap t(cfg, Goal{{15, 15, 0.0}, std::nullopt, {}});
  const Pose p{13, 14, 0.5};
  double expected = 1e9;
  for (Mode m : cfg.modes) {
    std::vector<ModalCurve> curves;
    t.curves.cheapest(m, p, t.goal.pose, std::nullopt, 0.0, 1, curves);
    for (const ModalCurve& c : curves) expected = std::min(expected, c.cost + (m == Mode::ackermann ? 0.0 : 1.0));
  }
  EXPECT_GT(expected, t.distance(p.position()));  // the curve term decides here, not h_2D
  EXPECT_NEAR(t.h(p, Mode::ackermann, false).order, expected, 1e-9);
}

class PaperScenario : public ::testing::TestWithParam<std::string> {};

// The planner minimises cost, not length: the multi-modal path is strictly cheaper, but it may be a little longer
// (env2-s1: a parallel slide into the slot, 10.5 m for cost 11.5, against the baseline's 10.0 m for 18.3).
TEST_P(PaperScenario, BothPlannersSucceedEndExactlyAndMultiModalIsCheaper) {
  const std::string file = std::string(QUADSTEER_SOURCE_DIR) + "/scenarios/" + GetParam() + ".json";
  const Scenario s = load_budgeted_scenario(file);
  const World world(s.map, s.robot);
  const PlannerConfig base_cfg = baseline_config(s.planner);
  HybridAStar multi_planner(world, s.planner), base_planner(world, base_cfg);
  Scenario s_base = s;
  s_base.start_mode = Mode::ackermann;
  s_base.goal_mode.reset();
  const PlanResult multi = multi_planner.plan(plan_request(s));
  const PlanResult base = base_planner.plan(plan_request(s_base));
  expect_valid_path(s, multi, s.planner);
  expect_valid_path(s_base, base, base_cfg);
  EXPECT_LT(multi.path.metrics.cost, base.path.metrics.cost);
  EXPECT_EQ(multi.source, PathSource::search);
  EXPECT_GE(multi.path.metrics.switches, 1) << "the multi-modal plan should use more than one mode";
}

INSTANTIATE_TEST_SUITE_P(SixCases, PaperScenario,
                         ::testing::Values("env1-s1", "env1-s2", "env1-s3", "env2-s1", "env2-s2", "env2-s3"));
