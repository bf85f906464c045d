// The time model of the time objective (kinematics/drive_time.hpp) against the trajectory back-end's raw timing,
// which computes the same figure independently (a profile over the whole segmented path, trajectory/): closed forms,
// random element sequences in every mode, and every scenario's plan under both objectives — the search's g at the goal
// is the raw path's raw_execution_time to 1e-9 s; the time bound is admissible against a converged reference; the
// guarantee holds in time.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <variant>
#include <vector>

#include "budgeted_scenario.hpp"
#include "planner_checks.hpp"
#include "quadsteer/io/scenario_json.hpp"
#include "quadsteer/kinematics/drive_time.hpp"
#include "quadsteer/plan/planner.hpp"
#include "quadsteer/search/heuristic.hpp"
#include "quadsteer/tools/random_problems.hpp"
#include "quadsteer/trajectory/trajectory.hpp"

using namespace quadsteer;
using namespace quadsteer::testing;

namespace {

double raw_trajectory_time(const Path& path, const World& world) {
  trajectory::TrajectoryOptions options;
  options.smooth = false;
  return trajectory::make_trajectory(path, world, options).metrics.raw_execution_time;
}

/// A random sequence of pieces and switches from `start`: steered arcs and straights of random lengths, both
/// directions, parallel straights and arcs (with the course continuing or jumping), spins both ways, switches.
std::vector<PathElement> random_elements(const Robot& robot, std::mt19937& rng, Pose at, Mode mode) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<PathElement> out;
  const std::array<Mode, 4> modes{Mode::ackermann, Mode::lateral, Mode::parallel, Mode::spin};
  double parallel_course = 0.0;
  for (int i = 0, n = 4 + static_cast<int>(unit(rng) * 10); i < n; ++i) {
    if (unit(rng) < 0.25) {
      const Mode to = modes[static_cast<std::size_t>(unit(rng) * 4) % 4];
      if (to != mode) out.push_back(ModeSwitch{at, mode, to}), mode = to;
      continue;
    }
    const double length = unit(rng) < 0.3 ? 0.05 + 0.2 * unit(rng) : 0.2 + 3.0 * unit(rng);
    MotionPiece piece;
    switch (mode) {
      case Mode::ackermann:
      case Mode::lateral: {
        const double steer = unit(rng) < 0.4 ? 0.0 : robot.params().max_steer * (2 * unit(rng) - 1);
        piece = MotionPiece::steered(robot, mode, at, unit(rng) < 0.3 ? -1 : 1, steer, length);
        break;
      }
      case Mode::parallel: {
        if (unit(rng) < 0.5) parallel_course += (unit(rng) - 0.5) * (unit(rng) < 0.5 ? 0.2 : 4.0);
        const double rate = unit(rng) < 0.4 ? (unit(rng) < 0.5 ? 1 : -1) * robot.max_curvature(Mode::parallel) * unit(rng) : 0.0;
        piece = MotionPiece::parallel(at, parallel_course, rate, length);
        parallel_course = piece.relative_course_at(length);
        break;
      }
      case Mode::spin: piece = MotionPiece::spin(robot, at, (unit(rng) < 0.5 ? -1 : 1) * 2.5 * unit(rng)); break;
    }
    at = piece.end();
    out.push_back(piece);
    // Sometimes the same input again: the run goes on without a stop.
    if (unit(rng) < 0.4) {
      MotionPiece again = piece;
      again.start = at;
      if (mode != Mode::spin) again.course = normalize_angle(piece.course + piece.course_rate * piece.length());
      at = again.end();
      out.push_back(again);
      if (mode == Mode::parallel) parallel_course = again.relative_course_at(again.length());
    }
  }
  return out;
}

}  // namespace

TEST(DriveTime, RestToRestClosedForms) {
  const Robot robot{RobotParams{}};
  const MotionLimits limits = drive_limits(robot);  // 1 m/s, 2 m/s²
  const RunInterval long_run{5.0, 1.0}, short_run{0.2, 1.0};
  EXPECT_NEAR(run_time(&long_run, 1, limits.a_max), 5.0 / 1.0 + 1.0 / 2.0, 1e-12);  // trapezoid
  EXPECT_NEAR(run_time(&short_run, 1, limits.a_max), 2.0 * std::sqrt(0.2 / 2.0), 1e-12);  // triangle
  // 2 m at 1 m/s then 2 m at 0.5 m/s, from rest to rest: accelerate to 1 (0.25 m), cruise 1.5 m, brake to 0.5
  // (0.1875 m, 0.25 s) — the join is at 2 m, so the braking starts 0.1875 m before it — then 0.5 m/s, brake 0.0625 m.
  const RunInterval two[2] = {{2.0, 1.0}, {2.0, 0.5}};
  const double first = 0.5 + (2.0 - 0.25 - 0.1875) / 1.0 + 0.25;
  const double second = (2.0 - 0.0625) / 0.5 + 0.25;
  EXPECT_NEAR(run_time(two, 2, limits.a_max), first + second, 1e-12);
}

TEST(DriveTime, StopsTurnsAndSwitchesAsTheTrajectoryDrivesThem) {
  const World world(empty_map(60, 60), RobotParams{});
  const Robot& robot = world.robot();
  const CostModel cost(CostWeights{}, robot);
  const Pose start{30, 30, 0};
  // A straight 4 m, then a reverse at full lock, a switch to parallel and 2 m sideways.
  const MotionPiece a = MotionPiece::steered(robot, Mode::ackermann, start, 1, 0.0, 4.0);
  const MotionPiece b = MotionPiece::steered(robot, Mode::ackermann, a.end(), -1, robot.params().max_steer, 1.0);
  const MotionPiece c = MotionPiece::parallel(b.end(), kPi / 2, 0.0, 2.0);
  const Path path = make_path(start, Mode::ackermann, {a, b, ModeSwitch{b.end(), Mode::ackermann, Mode::parallel}, c},
                              robot, cost);
  const WheelStates straight = robot.inverse_kinematics(Mode::ackermann, 0, 0);
  const WheelStates lock = robot.inverse_kinematics(Mode::ackermann, 0, robot.params().max_steer);
  const WheelStates sideways = robot.inverse_kinematics(Mode::parallel, 0, kPi / 2);
  const double rate = robot.params().max_steer_rate;
  const double expected = (4.0 + 0.5) + largest_wheel_turn(straight, lock) / rate + (1.0 + 0.5) +
                          std::max(robot.params().t_switch, largest_wheel_turn(lock, sideways) / rate) + (2.0 + 0.5);
  EXPECT_NEAR(path.metrics.drive_time, expected, 1e-12);
  EXPECT_NEAR(path.metrics.drive_time, raw_trajectory_time(path, world), 1e-9);
}

TEST(DriveTime, RandomElementSequencesMatchTheTrajectory) {
  const World world(empty_map(60, 60), RobotParams{});
  const Robot& robot = world.robot();
  const CostModel cost(CostWeights{}, robot);
  std::mt19937 rng(20261224);
  const std::array<Mode, 4> modes{Mode::ackermann, Mode::lateral, Mode::parallel, Mode::spin};
  for (int trial = 0; trial < 400; ++trial) {
    const Mode mode = modes[static_cast<std::size_t>(trial) % 4];
    const Pose start{30, 30, 0.3 * trial};
    const Path path = make_path(start, mode, random_elements(robot, rng, start, mode), robot, cost);
    EXPECT_NEAR(path.metrics.drive_time, raw_trajectory_time(path, world), 1e-9) << "trial " << trial;
  }
}

TEST(DriveTime, EveryScenarioPlanUnderTheCostObjectiveMatchesTheTrajectory) {
  for (const auto& entry : std::filesystem::directory_iterator(std::string(QUADSTEER_SOURCE_DIR) + "/scenarios")) {
    if (entry.path().extension() != ".json") continue;
    const Scenario s = load_budgeted_scenario(entry.path().string());
    const PlanResult r = plan_scenario(s);
    ASSERT_TRUE(r.success) << entry.path();
    ASSERT_TRUE(r.trajectory.has_value());
    EXPECT_NEAR(r.path.metrics.drive_time, r.trajectory->metrics.raw_execution_time, 1e-9) << entry.path();
  }
}

namespace {

/// Only the expansion budgets end a search: what these tests compare must not depend on the machine's speed (a
/// sanitizer build is several times slower, and the time limit would end its searches elsewhere).
PlannerConfig without_time_limit(PlannerConfig cfg = {}) {
  cfg.time_limit_ms = kNoTimeLimitMs;
  return cfg;
}

PlannerConfig for_time(PlannerConfig cfg = {}) {
  cfg.objective = Objective::time;
  return without_time_limit(cfg);
}

/// The driving time after each element of `path` (the clock at rest there): what g is at each node the path passes.
std::vector<double> times_along(const Path& path, const DriveTimer& timer) {
  std::vector<double> out;
  DriveState state = timer.start(path.start_mode);
  for (const PathElement& element : path.elements) {
    if (const auto* sw = std::get_if<ModeSwitch>(&element)) timer.add_switch(state, sw->to);
    else timer.add_piece(state, std::get<MotionPiece>(element));
    out.push_back(state.time);
  }
  return out;
}

}  // namespace

TEST(TimeObjective, TheSearchsTimeAtTheGoalIsTheRawTrajectorysOnEveryScenario) {
  for (const auto& entry : std::filesystem::directory_iterator(std::string(QUADSTEER_SOURCE_DIR) + "/scenarios")) {
    if (entry.path().extension() != ".json") continue;
    Scenario s = load_budgeted_scenario(entry.path().string());
    s.planner.objective = Objective::time;
    s.planner.refine = false;
    const PlanResult searched = plan_scenario(s);
    s.planner.refine = true;
    const PlanResult refined = plan_scenario(s);
    for (const PlanResult* r : {&searched, &refined}) {
      ASSERT_TRUE(r->success) << entry.path();
      ASSERT_TRUE(r->trajectory.has_value());
      EXPECT_NEAR(r->path.metrics.drive_time, r->trajectory->metrics.raw_execution_time, 1e-9) << entry.path();
      EXPECT_LE(r->lower_bound, r->path.metrics.drive_time + 1e-12);
      EXPECT_GE(r->gap, 0.0);
    }
    // Unrefined, the plan is the fastest path a search found, and g at the goal, as the search summed it step by
    // step, is that path's raw time.
    const SearchReport& winner = searched.source == PathSource::single_mode ? *searched.single_mode : searched.search;
    EXPECT_NEAR(winner.best_cost, searched.path.metrics.drive_time, 1e-9) << entry.path();
    // Refinement starts from the same searches' paths and keeps a change only where the time falls.
    ASSERT_TRUE(refined.refinement.ran) << entry.path();
    EXPECT_LE(refined.refinement.drive_time_after, refined.refinement.drive_time_before + 1e-12) << entry.path();
    EXPECT_EQ(refined.refinement.drive_time_after, refined.path.metrics.drive_time) << entry.path();
    EXPECT_LE(refined.path.metrics.drive_time, searched.path.metrics.drive_time + 1e-12) << entry.path();
    EXPECT_EQ(refined.search.expansions, searched.search.expansions) << entry.path();
  }
}

TEST(TimeObjective, NeverSlowerThanTheCostObjectivesPlan) {
  // The search runs as the cost objective's and the plan is the fastest of that objective's plan and the searches'
  // fastest paths, each refined for time: never slower than what "cost" returns (docs/planner.md).
  int faster = 0, problems = 0;
  for (int index = 0; index < 16; ++index) {
    PlannerConfig cfg = without_time_limit();
    if (index % 3 == 1) cfg.modes.push_back(Mode::spin);
    Scenario by_cost = random_problem(7, index, RobotParams{}, cfg);
    Scenario by_time = by_cost;
    by_time.planner.objective = Objective::time;
    const PlanResult c = plan_scenario(by_cost), t = plan_scenario(by_time);
    ASSERT_EQ(c.success, t.success) << by_cost.name;
    if (!c.success) continue;
    ++problems;
    expect_valid_path(by_time, t, by_time.planner);
    EXPECT_LE(t.path.metrics.drive_time, c.path.metrics.drive_time + 1e-9) << by_cost.name;
    // The multi-modal search is the cost objective's, node for node.
    EXPECT_EQ(t.search.expansions, c.search.expansions) << by_cost.name;
    EXPECT_EQ(t.search.first_expansions, c.search.first_expansions) << by_cost.name;
    faster += t.path.metrics.drive_time < c.path.metrics.drive_time - 1e-9;
  }
  EXPECT_GE(problems, 14);
  EXPECT_GE(faster, problems / 3) << "planning for time should often find a faster path than planning for cost";
}

TEST(TimeObjective, NeverSlowerThanTheStartModeAloneAndEveryCheckPasses) {
  int faster = 0, problems = 0;
  for (int index = 0; index < 24; ++index) {
    PlannerConfig cfg = for_time();
    if (index % 2) cfg.modes.push_back(Mode::spin);
    const Scenario s = random_problem(5, index, RobotParams{}, cfg);
    const PlanResult multi = plan_scenario(s);
    Scenario alone = s;
    alone.planner.modes = {s.start_mode};
    const PlanResult single = plan_scenario(alone);
    if (!single.success) continue;
    ++problems;
    expect_valid_path(s, multi, s.planner);
    ASSERT_TRUE(multi.trajectory.has_value());
    EXPECT_NEAR(multi.path.metrics.drive_time, multi.trajectory->metrics.raw_execution_time, 1e-9) << s.name;
    EXPECT_LE(multi.path.metrics.drive_time, single.path.metrics.drive_time + 1e-9) << s.name;
    faster += multi.path.metrics.drive_time < single.path.metrics.drive_time - 1e-9;
    if (multi.refinement.ran) {
      EXPECT_LE(multi.refinement.drive_time_after, multi.refinement.drive_time_before + 1e-12);
    }
  }
  EXPECT_GE(problems, 20);
  EXPECT_GE(faster, problems / 4) << "the multi-modal plans should often drive faster than the start mode alone";
}

namespace {

/// A small problem searched to convergence: a 12 × 9 m room with a wall stub, start and goal drawn until both
/// footprints are free.
Scenario small_problem(std::mt19937& rng, bool spin) {
  Scenario s;
  s.name = "small";
  s.map.width = 12.0;
  s.map.height = 9.0;
  s.map.resolution = 0.05;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  s.map.obstacles.push_back(RectObstacle{4.0 + 4.0 * u(rng), 0.0, 0.4, 3.0 + 3.0 * u(rng)});
  s.planner = for_time();
  s.planner.heuristic = HeuristicKind::admissible;
  s.planner.max_expansions = 3000000;
  s.planner.time_limit_ms = 120000;
  s.planner.improvement_ratio = 1e9;
  s.planner.improvement_min_expansions = 3000000;
  s.planner.single_mode_search = false;
  if (spin) s.planner.modes.push_back(Mode::spin);
  const World world(s.map, s.robot);
  auto free_pose = [&](double x0, double x1) {
    for (;;) {
      const Pose p{x0 + (x1 - x0) * u(rng), 1.0 + 7.0 * u(rng), kPi * (2 * u(rng) - 1)};
      if (world.footprint().inside_map(p) && world.footprint().clearance_lower_bound(OrientedPose::of(p)) > 0.1) return p;
    }
  };
  s.start = free_pose(1.0, 3.5);
  s.goal = free_pose(8.5, 11.0);
  return s;
}

}  // namespace

TEST(TimeObjective, TheTimeBoundIsAdmissibleAgainstAConvergedReference) {
  // Searched to convergence with the admissible heuristic (plain A* on time): at every node the path passes, the
  // bound is at most the time the rest of the path takes, and the plan's lower bound at most its time.
  std::mt19937 rng(26);
  int checked = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const Scenario s = small_problem(rng, trial % 2 == 1);
    const World world(s.map, s.robot);
    const HybridAStar planner(world, planner_config(s));
    const PlanResult r = planner.plan(plan_request(s));
    ASSERT_TRUE(r.success) << "trial " << trial;
    ASSERT_TRUE(r.converged()) << "trial " << trial << ": " << r.expansions << " expansions";
    ++checked;
    const double total = r.path.metrics.drive_time;
    EXPECT_LE(r.lower_bound, total + 1e-12);
    // The default search (ordered and pruned by cost, keeping the fastest path besides) proves its lower bound from
    // every node the cost left out: it holds against the reference too.
    Scenario by_default = s;
    by_default.planner = for_time();
    if (trial % 2 == 1) by_default.planner.modes.push_back(Mode::spin);
    const PlanResult d = plan_scenario(by_default);
    ASSERT_TRUE(d.success) << "trial " << trial;
    EXPECT_LE(d.lower_bound, total + 1e-9) << "trial " << trial;
    EXPECT_GT(d.lower_bound, 0.5 * total) << "trial " << trial << ": a bound worth having";
    const DriveTimer timer(world.robot(), drive_limits(world.robot()));
    const std::vector<double> times = times_along(r.path, timer);
    // The heuristic of a search of this plan, over the same grids.
    const PlannerConfig& cfg = s.planner;
    const CentreGrid grid(world, cfg.xy_resolution);
    const Goal goal = plan_request(s).goal;
    ObstacleDistance octile(grid, goal.pose.position(), goal.tolerance.xy, GridMetric::octile);
    ObstacleDistance chebyshev(grid, goal.pose.position(), goal.tolerance.xy, GridMetric::chebyshev);
    const ModalConnector curves(world.robot(), cfg.weights);
    Heuristic h(world, cfg, cfg.modes, curves, {octile, chebyshev}, goal);
    EXPECT_LE(h.bound(s.start, s.start_mode, true), total + 1e-9) << "trial " << trial;
    EXPECT_GT(h.bound(s.start, s.start_mode, true), 0.5 * total) << "trial " << trial << ": a bound worth having";
    Mode mode = s.start_mode;
    for (std::size_t k = 0; k < r.path.elements.size(); ++k) {
      const PathElement& e = r.path.elements[k];
      Pose at;
      if (const auto* sw = std::get_if<ModeSwitch>(&e)) {
        mode = sw->to;
        at = sw->pose;
      } else {
        at = std::get<MotionPiece>(e).end();
      }
      EXPECT_LE(h.bound(at, mode, false), total - times[k] + 1e-9) << "trial " << trial << " element " << k;
    }
  }
  EXPECT_EQ(checked, 6);
}

TEST(TimeObjective, RefinementNeverRaisesTheTimeAndKeepsEveryCheck) {
  for (int index = 0; index < 16; ++index) {
    PlannerConfig cfg = for_time();
    if (index % 2) cfg.modes.push_back(Mode::spin);
    const Scenario s = random_problem(11, index, RobotParams{}, cfg);
    const PlanResult r = plan_scenario(s);
    if (!r.success) continue;
    expect_valid_path(s, r, s.planner);
    ASSERT_TRUE(r.refinement.ran) << s.name;
    EXPECT_LE(r.refinement.drive_time_after, r.refinement.drive_time_before + 1e-12) << s.name;
    EXPECT_EQ(r.refinement.drive_time_after, r.path.metrics.drive_time) << s.name;
  }
}

TEST(TimeObjective, SameInputSameOutput) {
  const Scenario s = random_problem(5, 3, RobotParams{}, for_time());
  const PlanResult a = plan_scenario(s), b = plan_scenario(s);
  ASSERT_TRUE(a.success);
  EXPECT_EQ(a.path.metrics.drive_time, b.path.metrics.drive_time);
  EXPECT_EQ(a.expansions, b.expansions);
  EXPECT_EQ(a.path.waypoints.size(), b.path.waypoints.size());
}
