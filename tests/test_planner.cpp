// The multi-modal Hybrid A*: success and failure cases, path validity checked independently (exact
// obstacle geometry, kinematics between waypoints, cost re-evaluated from the dense waypoints), the paper's
// six scenarios, and properties of the heuristic.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "quadsteer/heuristic.hpp"
#include "quadsteer/io/scenario_json.hpp"
#include "quadsteer/planner.hpp"

using namespace quadsteer;

namespace {

MapSpec empty_map(double w, double h) {
  MapSpec spec;
  spec.width = w;
  spec.height = h;
  spec.resolution = 0.05;
  return spec;
}

PlanResult plan_in(const World& world, PlannerConfig cfg, const Pose& start, const Pose& goal,
                   std::optional<Mode> goal_mode = std::nullopt) {
  HybridAStar planner(world, cfg);
  return planner.plan({start, cfg.modes.front(), goal, goal_mode, false});
}

PlannerConfig baseline_config(PlannerConfig cfg = {}) {
  cfg.modes = {Mode::ackermann};
  return cfg;
}

/// The robot rectangle at a pose does not touch any obstacle's exact shape and lies inside the map.
void expect_footprint_free(const Scenario& s, const Pose& p, const std::string& where) {
  const OrientedRect rect{{p.x, p.y}, p.theta, s.robot.length / 2, s.robot.width / 2};
  for (const Vec2& c : rect.corners()) {
    ASSERT_GE(c.x(), s.map.origin.x()) << where;
    ASSERT_LE(c.x(), s.map.origin.x() + s.map.width) << where;
    ASSERT_GE(c.y(), s.map.origin.y()) << where;
    ASSERT_LE(c.y(), s.map.origin.y() + s.map.height) << where;
  }
  for (std::size_t i = 0; i < s.map.obstacles.size(); ++i)
    ASSERT_FALSE(intersects(rect, s.map.obstacles[i])) << where << " hits obstacle " << i;
}

/// Consecutive waypoints obey their mode's kinematics; a switch keeps the pose.
void expect_kinematically_feasible(const Path& path, const Robot& robot) {
  const auto& w = path.waypoints;
  for (std::size_t i = 1; i < w.size(); ++i) {
    const Pose& a = w[i - 1].pose;
    const Pose& b = w[i].pose;
    const double dx = b.x - a.x, dy = b.y - a.y, chord = std::hypot(dx, dy);
    const double dtheta = angle_difference(b.theta, a.theta);
    const std::string at = "waypoint " + std::to_string(i);
    if (w[i].mode != w[i - 1].mode) {  // a mode switch happens in place
      EXPECT_EQ(chord, 0.0) << at;
      EXPECT_EQ(dtheta, 0.0) << at;
      continue;
    }
    const Mode m = w[i - 1].mode;
    const double mid = a.theta + 0.5 * dtheta;  // chord direction of a circular arc
    const double along = dx * std::cos(mid) + dy * std::sin(mid);
    const double across = -dx * std::sin(mid) + dy * std::cos(mid);
    switch (m) {
      case Mode::ackermann:
      case Mode::lateral: {
        EXPECT_NEAR(m == Mode::ackermann ? across : along, 0.0, 1e-9) << at << " slips";
        const double radius = 1.0 / robot.max_curvature(m);
        EXPECT_LE(std::abs(dtheta), 2 * std::asin(std::min(1.0, chord / (2 * radius))) + 1e-9) << at << " too sharp";
        break;
      }
      case Mode::parallel: EXPECT_EQ(b.theta, a.theta) << at << " parallel turned"; break;
      case Mode::spin: EXPECT_LT(chord, 1e-12) << at << " spin moved"; break;
    }
  }
}

/// The paper's g(n) recomputed from the dense waypoints alone: each interval holds the input of its first
/// waypoint, charged per Δs of travel; junction terms where the input changes; switch costs.
double cost_from_waypoints(const Path& path, const Robot& robot, const CostWeights& c) {
  const auto& w = path.waypoints;
  const double ds = robot.step_length();
  double cost = 0.0;
  bool moved = false;
  int previous_interval = -1;  // index of the previous motion interval's first waypoint, in the same mode
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    if (w[i + 1].mode != w[i].mode) {
      cost += robot.switch_cost(!moved);
      previous_interval = -1;
      continue;
    }
    const double len = w[i + 1].s - w[i].s;
    if (len <= 0) continue;
    const Waypoint& in = w[i];
    double per_step = 0.0;
    if (in.mode == Mode::ackermann && in.direction < 0) per_step += c.reverse;
    if (in.mode == Mode::ackermann || in.mode == Mode::lateral) per_step += c.steer * std::abs(in.steer);
    cost += len + per_step * len / ds;
    if (previous_interval >= 0) {
      const Waypoint& before = w[previous_interval];
      const double change = in.mode == Mode::parallel ? std::abs(angle_difference(in.steer, before.steer))
                                                      : std::abs(in.steer - before.steer);
      cost += c.steer_change * change;
      if (in.mode != Mode::spin && in.direction != before.direction) cost += c.direction_change;
    }
    previous_interval = static_cast<int>(i);
    moved = true;
  }
  return cost;
}

void expect_valid_path(const Scenario& s, const PlanResult& r, const PlannerConfig& cfg) {
  ASSERT_TRUE(r.success) << s.name << ": " << reason_name(r.reason);
  const Path& path = r.path;
  ASSERT_GE(path.waypoints.size(), 2u);
  const Pose& first = path.waypoints.front().pose;
  const Pose& last = path.waypoints.back().pose;
  EXPECT_NEAR(first.x, s.start.x, 1e-6);
  EXPECT_NEAR(first.y, s.start.y, 1e-6);
  EXPECT_NEAR(angle_difference(first.theta, s.start.theta), 0.0, 1e-6);
  EXPECT_NEAR(last.x, s.goal.x, 1e-6);
  EXPECT_NEAR(last.y, s.goal.y, 1e-6);
  // A parallel finish keeps its heading: it may differ from the goal's by the parallel tolerance.
  const double heading_tolerance = path.waypoints.back().mode == Mode::parallel ? cfg.parallel_heading_tolerance + 1e-9 : 1e-6;
  EXPECT_LE(std::abs(angle_difference(last.theta, s.goal.theta)), heading_tolerance);
  if (s.goal_mode) EXPECT_EQ(path.waypoints.back().mode, *s.goal_mode);
  for (std::size_t i = 0; i < path.waypoints.size(); ++i)
    expect_footprint_free(s, path.waypoints[i].pose, s.name + " waypoint " + std::to_string(i));
  for (std::size_t i = 1; i < path.waypoints.size(); ++i) {
    const double travelled = path.waypoints[i].s - path.waypoints[i - 1].s;
    EXPECT_LE(travelled, 0.05 + 1e-9);
    EXPECT_GE(travelled, 0.0);
  }
  const Robot robot(s.robot);
  expect_kinematically_feasible(path, robot);
  EXPECT_NEAR(cost_from_waypoints(path, robot, cfg.weights), path.metrics.cost, 1e-6);
  double segment_length = 0.0;
  for (const PathSegment& seg : path.segments) segment_length += seg.length;
  EXPECT_NEAR(segment_length, path.metrics.length, 1e-9);
  EXPECT_NEAR(path.waypoints.back().s, path.metrics.length, 1e-9);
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
  cfg.xy_resolution = 0.25;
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
  EXPECT_EQ(r.expansions, 5);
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
  const PlanResult r = planner.plan({{2, 2, 0}, Mode::ackermann, {10, 2, M_PI / 2}, std::nullopt, true});
  ASSERT_TRUE(r.success);
  EXPECT_EQ(r.trace.size(), std::min<std::size_t>(50, r.expansions));
  EXPECT_EQ(r.trace.front().parent, -1);
  for (std::size_t i = 1; i < r.trace.size(); ++i) EXPECT_LT(r.trace[i].parent, static_cast<int>(i));
}

TEST(ObstacleDistance, EqualsTheOctileDistanceOnAnEmptyMap) {
  const World world(empty_map(6, 4), RobotParams{});
  const CentreGrid grid(world, 0.1);
  ObstacleDistance d(grid, {0.55, 0.45});  // goal cell (5, 4)
  for (int c = 4; c < 56; c += 7)
    for (int r = 4; r < 36; r += 5) {
      const int dc = std::abs(c - 5), dr = std::abs(r - 4);
      const double octile = 0.1 * (std::max(dc, dr) - std::min(dc, dr)) + 0.1 * std::sqrt(2.0) * std::min(dc, dr);
      EXPECT_NEAR(d({(c + 0.5) * 0.1, (r + 0.5) * 0.1}), octile, 1e-9) << c << "," << r;
    }
}

TEST(Heuristic, AdmissibleNeverExceedsTheCostOfAFeasibleCurve) {
  const World world(empty_map(30, 30), RobotParams{});
  PlannerConfig cfg;
  cfg.heuristic = HeuristicKind::admissible;
  cfg.modes = {Mode::ackermann, Mode::lateral, Mode::parallel, Mode::spin};
  const ModalConnector curves(world.robot(), cfg.weights, cfg.parallel_heading_tolerance);
  const Pose goal{15, 15, 0.3};
  const CentreGrid grid(world, cfg.xy_resolution);
  Heuristic h(world, cfg, curves, grid, goal, std::nullopt);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> xy(8, 22), th(-M_PI, M_PI);
  for (int i = 0; i < 2000; ++i) {
    const Pose p{xy(rng), xy(rng), th(rng)};
    for (Mode m : cfg.modes) {
      const ModalCurve c = curves.connect(m, p, goal);
      if (c.exists) EXPECT_LE(h(p, Mode::ackermann), c.cost + (m == Mode::ackermann ? 0.0 : 1.0) + 1e-9);
    }
  }
}

TEST(Heuristic, PaperTakesTheCheapestModeCurvePlusItsSwitch) {
  const World world(empty_map(30, 30), RobotParams{});
  PlannerConfig cfg;
  const ModalConnector curves(world.robot(), cfg.weights, cfg.parallel_heading_tolerance);
  const Pose goal{15, 15, 0.0};
  const CentreGrid grid(world, cfg.xy_resolution);
  Heuristic h(world, cfg, curves, grid, goal, std::nullopt);
  // 3 m straight to the left with the same heading: lateral reverses 3 m, parallel translates 3 m, and
  // ackermann needs a parallel-parking Reeds–Shepp path (R = 0.589 m).
  const Pose p{15, 12, 0.0};
  const double rs_ackermann = rs::ReedsShepp(0.68 / (2 * std::tan(M_PI / 6))).distance(p, goal);
  EXPECT_GT(rs_ackermann, 3.0);
  EXPECT_NEAR(h(p, Mode::ackermann), std::min(rs_ackermann, 3.0 + 1.0), 1e-9);
  EXPECT_NEAR(h(p, Mode::parallel), 3.0, 1e-9);
  EXPECT_NEAR(h(p, Mode::lateral), 3.0, 1e-9);
  // Turned by 90°, parallel is out (heading) and lateral must turn: the 2-D term is just the distance.
  const Pose q{15, 12, M_PI / 2};
  EXPECT_NEAR(h(q, Mode::lateral), std::min(rs::ReedsShepp(0.52 / (2 * std::tan(M_PI / 6))).distance(
                                                {q.x, q.y, q.theta - M_PI / 2}, {goal.x, goal.y, goal.theta - M_PI / 2}),
                                            1.0 + rs::ReedsShepp(0.68 / (2 * std::tan(M_PI / 6))).distance(q, goal)),
              1e-9);
}

class PaperScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(PaperScenario, BothPlannersSucceedAndMultiModalIsCheaperAndNoLonger) {
  const std::string file = std::string(QUADSTEER_SOURCE_DIR) + "/scenarios/" + GetParam() + ".json";
  const Scenario s = io::load_scenario_file(file).scenario;
  const World world(s.map, s.robot);
  const PlannerConfig base_cfg = baseline_config(s.planner);
  HybridAStar multi_planner(world, s.planner), base_planner(world, base_cfg);
  const PlanResult multi = multi_planner.plan({s.start, s.start_mode, s.goal, s.goal_mode, false});
  const PlanResult base = base_planner.plan({s.start, Mode::ackermann, s.goal, std::nullopt, false});
  expect_valid_path(s, multi, s.planner);
  Scenario s_base = s;
  s_base.goal_mode.reset();
  expect_valid_path(s_base, base, base_cfg);
  EXPECT_LT(multi.path.metrics.cost, base.path.metrics.cost);
  EXPECT_LE(multi.path.metrics.length, base.path.metrics.length * 1.01);
  EXPECT_GE(multi.path.metrics.switches, 1) << "the multi-modal plan should use more than one mode";
}

INSTANTIATE_TEST_SUITE_P(SixCases, PaperScenario,
                         ::testing::Values("env1-s1", "env1-s2", "env1-s3", "env2-s1", "env2-s2", "env2-s3"));
