// What the incumbent search promises (docs/planner.md, "When the search stops"): multi-modal plans never
// costlier than the Ackermann-only one, exact goal poses, goal regions, the bound and the stopping rule, on the
// sweep's worst cases from before the incumbent search and on random problems nobody tuned for.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "budgeted_scenario.hpp"
#include "planner_checks.hpp"
#include "quadsteer/io/scenario_json.hpp"
#include "quadsteer/plan/planner.hpp"
#include "quadsteer/tools/random_problems.hpp"

using namespace quadsteer;
using namespace quadsteer::testing;

namespace {

PlanResult plan_with_modes(const Scenario& s, const std::vector<Mode>& modes) {
  Scenario copy = s;
  copy.planner.modes = modes;
  copy.planner.time_limit_ms = kNoTimeLimitMs;
  const World world(copy.map, copy.robot);
  return HybridAStar(world, copy.planner).plan(plan_request(copy));
}

Scenario with_modes(Scenario s, const std::vector<Mode>& modes) {
  s.planner.modes = modes;
  return s;
}

/// An open map with the goal `length` metres straight ahead of the start: the straight line is the cheapest path.
Scenario straight_ahead(double length) {
  Scenario s;
  s.map = empty_map(length + 4, 6);
  s.start = {2, 3, 0};
  s.goal = {2 + length, 3, 0};
  return s;
}

const std::vector<Mode> kAckermann{Mode::ackermann};
const std::vector<Mode> kDefault{Mode::ackermann, Mode::lateral, Mode::parallel};

}  // namespace

// ---- the sweep's worst cases of the first-hit search ---------------------------------------------------------

class SweepRegression : public ::testing::TestWithParam<std::string> {};

TEST_P(SweepRegression, MultiModalIsNoCostlierThanTheBaselineAndEndsExactly) {
  const std::string file = std::string(QUADSTEER_SOURCE_DIR) + "/tests/data/sweep/" + GetParam() + ".json";
  const Scenario s = io::load_scenario_file(file).scenario;
  const PlanResult base = plan_with_modes(s, kAckermann);
  const PlanResult multi = plan_with_modes(s, kDefault);
  expect_valid_path(with_modes(s, kAckermann), base, s.planner);
  expect_valid_path(s, multi, s.planner);
  EXPECT_LE(multi.path.metrics.cost, base.path.metrics.cost);
}

// Five where the multi-modal plan cost 1.4–2.9× the baseline's, two where it ended 0.8–1° off the goal heading.
INSTANTIATE_TEST_SUITE_P(Seed1, SweepRegression,
                         ::testing::Values("sweep-1-40-parking", "sweep-1-79-maze", "sweep-1-144-parking",
                                           "sweep-1-147-maze", "sweep-1-200-parking", "sweep-1-220-parking",
                                           "sweep-1-22-corridor"));

// Where 0.3.0's path passed 3.1 mm into a wall between two waypoints 5 cm apart (issue 25): the independent check
// in expect_valid_path tests every millimetre between them.
INSTANTIATE_TEST_SUITE_P(BetweenSamples, SweepRegression, ::testing::Values("sweep-1-123-maze"));

// ---- the independent check looks between waypoints ----------------------------------------------------------

TEST(IndependentCheck, FindsAWallBetweenTwoWaypointsThatBothClearIt) {
  // A spin of 0.05 rad is one waypoint interval. A corner's arc bulges R·(1 − cos 0.025) ≈ 0.4 mm beyond the chord
  // between its two ends; a 0.1 mm post 0.25 mm inside the arc at its middle is clear of both waypoints' rectangles
  // and hit by the pose halfway.
  Scenario s;
  s.map = empty_map(10, 10);
  s.start = {5, 5, 0};
  const Robot robot(s.robot);
  const MotionPiece spin = MotionPiece::spin(robot, s.start, 0.05);
  const Path path = make_path(s.start, Mode::spin, {spin}, robot, CostModel(CostWeights{}, robot));
  ASSERT_EQ(path.waypoints.size(), 2u);
  s.goal = path.waypoints.back().pose;
  s.start_mode = Mode::spin;
  EXPECT_EQ(tools::independent_check(s, path), "");  // nothing in the way yet
  const double r = 0.5 * std::hypot(s.robot.length, s.robot.width), corner = std::atan2(s.robot.width, s.robot.length);
  const double at = 0.025 + corner, inside = r - 0.25e-3 - 0.1e-3;
  s.map.obstacles.push_back(CircleObstacle{5 + inside * std::cos(at), 5 + inside * std::sin(at), 0.1e-3});
  expect_footprint_free(s, path.waypoints.front().pose, "the spin's start");
  expect_footprint_free(s, path.waypoints.back().pose, "the spin's end");
  const std::string wrong = tools::independent_check(s, path);
  EXPECT_NE(wrong.find("between waypoints 0 and 1: collides"), std::string::npos) << wrong;
}

TEST(IndependentCheck, RefusesASteeredRobotThatSlidesSideways) {
  // Two waypoints in ackermann mode 5 cm apart across the heading: no steer angle drives that.
  Scenario s;
  s.map = empty_map(10, 10);
  s.start = {5, 5, 0};
  const Robot robot(s.robot);
  Path path = make_path(s.start, Mode::lateral, {MotionPiece::steered(robot, Mode::lateral, s.start, 1, 0.0, 0.05)}, robot,
                        CostModel(CostWeights{}, robot));
  s.goal = path.waypoints.back().pose;
  s.start_mode = Mode::lateral;
  EXPECT_EQ(tools::independent_check(s, path), "");
  for (Waypoint& w : path.waypoints) w.mode = Mode::ackermann;
  s.start_mode = Mode::ackermann;
  const std::string wrong = tools::independent_check(s, path);
  EXPECT_NE(wrong.find("slides sideways"), std::string::npos) << wrong;
}

// ---- every scenario in the repository ends exactly at its goal ------------------------------------------------

TEST(ScenarioFiles, EveryPathEndsExactlyAtItsGoalAndPassesTheIndependentChecks) {
  int planned = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(QUADSTEER_SOURCE_DIR) + "/scenarios")) {
    if (entry.path().extension() != ".json") continue;
    const Scenario s = load_budgeted_scenario(entry.path().string());
    SCOPED_TRACE(s.name);
    const World world(s.map, s.robot);
    const PlanResult r = HybridAStar(world, s.planner).plan(plan_request(s));
    expect_valid_path(s, r, s.planner);
    ++planned;
  }
  EXPECT_GE(planned, 9);
}

// ---- enabling modes never raises the cost --------------------------------------------------------------------

TEST(SearchQuality, EnablingModesNeverRaisesTheCostAboveAckermannOnly) {
  // Random problems of every kind, with a smaller budget so the test stays quick; the guarantee does not depend
  // on the budget (the plan runs the Ackermann-only search itself, with the same budget).
  const std::vector<std::vector<Mode>> mode_sets{
      {Mode::ackermann, Mode::lateral},
      {Mode::ackermann, Mode::parallel},
      {Mode::ackermann, Mode::lateral, Mode::parallel},
      {Mode::ackermann, Mode::lateral, Mode::parallel, Mode::spin}};
  int compared = 0, cheaper = 0;
  for (int i = 0; i < 12; ++i) {
    PlannerConfig cfg;
    cfg.max_expansions = 20000;
    const Scenario s = random_problem(7, i, RobotParams{}, cfg);
    const PlanResult base = plan_with_modes(s, kAckermann);
    if (!base.success) continue;
    for (const std::vector<Mode>& modes : mode_sets) {
      const PlanResult multi = plan_with_modes(s, modes);
      ASSERT_TRUE(multi.success) << s.name << ": the Ackermann-only path alone is one";
      expect_valid_path(with_modes(s, modes), multi, s.planner);
      EXPECT_LE(multi.path.metrics.cost, base.path.metrics.cost) << s.name;
      ++compared;
      cheaper += multi.path.metrics.cost < base.path.metrics.cost - 1e-9;
    }
  }
  EXPECT_GE(compared, 32);
  EXPECT_GT(cheaper, 0) << "some mode set should beat the baseline, or the comparison says nothing";
}

TEST(SearchQuality, TheSingleModeSearchStopsAsSoonAsItCannotBeatTheMultiModalPath) {
  // Straight ahead: both searches drive the 6 m line, the cheapest path there is. The Ackermann-only search runs
  // second and ends at once: no open node can lead to anything cheaper than the multi-modal path.
  const Scenario s = straight_ahead(6.0);
  const PlanResult r = plan_with_modes(s, kDefault);
  expect_valid_path(s, r, s.planner);
  EXPECT_EQ(r.source, PathSource::search);
  EXPECT_NEAR(r.path.metrics.cost, 6.0, 1e-9);
  ASSERT_TRUE(r.single_mode.has_value());
  EXPECT_TRUE(r.single_mode->converged);
  EXPECT_EQ(r.single_mode->stopped_by, StopCause::none);
  EXPECT_LE(r.single_mode->expansions, 2);
}

TEST(SearchQuality, TheSingleModePathIsReturnedWhenItIsCheaperAndSaysSo) {
  // The multi-modal search stops improving after its budget; on some random problems the Ackermann-only search,
  // with its own budget, ends on a cheaper path. The plan returns that one and names it.
  int single_mode_wins = 0;
  for (int i = 0; i < 16; ++i) {
    PlannerConfig cfg;
    cfg.max_expansions = 20000;
    Scenario s = random_problem(11, i, RobotParams{}, cfg);
    const PlanResult r = plan_with_modes(s, kDefault);
    if (!r.success) continue;
    expect_valid_path(s, r, s.planner);
    ASSERT_TRUE(r.single_mode.has_value());
    if (r.source == PathSource::single_mode) {
      ++single_mode_wins;
      EXPECT_TRUE(r.single_mode->found);
      EXPECT_LT(r.single_mode->best_cost, r.search.found ? r.search.best_cost : 1e300);
    } else {
      EXPECT_TRUE(r.search.found);
    }
  }
  EXPECT_GT(single_mode_wins, 0) << "no problem exercised the single-mode path";
}

TEST(SearchQuality, AMainSearchWithoutAPathStopsOnTheBudgetOfTheSingleModePath) {
  // On this field the Ackermann-only search finds its path at 14 expansions and the multi-modal search finds
  // nothing cheaper; it used to flood all 200 000 of max_expansions (1.9 s against the baseline's 1 ms). Once
  // the single-mode path exists, a main search still without one stops at S + improvement_ratio·S,
  // S = min(2.5·E, max_expansions / 4), E the single-mode search's first-path expansions (docs/planner.md).
  const std::string file = std::string(QUADSTEER_SOURCE_DIR) + "/tests/data/sweep/sweep-1-25-field.json";
  const Scenario s = io::load_scenario_file(file).scenario;
  const PlanResult r = plan_with_modes(s, kDefault);
  expect_valid_path(s, r, s.planner);
  ASSERT_TRUE(r.single_mode.has_value());
  ASSERT_TRUE(r.single_mode->found);
  EXPECT_EQ(r.source, PathSource::single_mode);
  EXPECT_FALSE(r.search.found);
  EXPECT_EQ(r.search.stopped_by, StopCause::improvement);
  const double at_max_weight =
      std::min(2.5 * r.single_mode->first_expansions, 0.25 * s.planner.max_expansions);
  EXPECT_EQ(r.search.expansions, static_cast<int>(at_max_weight * (1.0 + s.planner.improvement_ratio)));
  EXPECT_LT(r.search.expansions, s.planner.max_expansions / 100);
  // The path is the baseline's: the same search, run alone.
  const PlanResult base = plan_with_modes(s, kAckermann);
  EXPECT_DOUBLE_EQ(r.path.metrics.cost, base.path.metrics.cost);
}

// ---- the stopping rule ---------------------------------------------------------------------------------------

TEST(SearchQuality, ConvergesWhenTheBoundMeetsTheIncumbent) {
  // An open map and a goal straight ahead: the bound of every node off the straight line exceeds the line's cost.
  const Scenario s = straight_ahead(7.0);
  const PlanResult r = plan_with_modes(s, kAckermann);
  expect_valid_path(with_modes(s, kAckermann), r, s.planner);
  EXPECT_TRUE(r.search.converged);
  EXPECT_EQ(r.stopped_by(), StopCause::none);
  EXPECT_NEAR(r.search.lower_bound, r.path.metrics.cost, 1e-9);
}

// ---- the proven gap ------------------------------------------------------------------------------------------

/// The converged reference of `s`: plain A* on the admissible bound, run to the end (docs/planner.md) or to
/// `budget` expansions (then it has not converged).
PlanResult converged_reference(Scenario s, int budget) {
  s.planner.heuristic = HeuristicKind::admissible;
  s.planner.max_expansions = budget;
  s.planner.improvement_ratio = 1e9;
  s.planner.improvement_min_expansions = budget;
  s.planner.single_mode_search = false;
  s.planner.time_limit_ms = kNoTimeLimitMs;
  const World world(s.map, s.robot);
  return HybridAStar(world, s.planner).plan(plan_request(s));
}

TEST(ProvenGap, TheLowerBoundNeverExceedsTheConvergedReferenceOnRandomProblems) {
  // Problems nobody tuned for (seed 3, every kind): the plan's lower bound, the bound at the start alone (a
  // search of one expansion) and the bound with a tenth of the budget are all at most the reference optimum,
  // and the reported gap is what its definition says.
  int compared = 0;
  for (int i : {1, 5, 9, 13, 17, 21, 0, 4}) {  // fields and parking lots: their references converge in seconds
    Scenario s = random_problem(3, i);
    SCOPED_TRACE(s.name);
    s.planner.time_limit_ms = kNoTimeLimitMs;
    const PlanResult reference = converged_reference(s, 150000);
    if (!reference.success || !reference.search.converged) continue;
    const PlanResult r = plan_with_modes(s, s.planner.modes);
    ASSERT_TRUE(r.success);
    EXPECT_LE(r.lower_bound, reference.path.metrics.cost + 1e-9);
    EXPECT_LE(r.lower_bound, r.path.metrics.cost);
    EXPECT_GE(r.lower_bound, 0.0);
    EXPECT_NEAR(r.gap, (r.path.metrics.cost - r.lower_bound) / r.path.metrics.cost, 1e-12);
    for (int budget : {1, 100}) {
      Scenario cut = s;
      cut.planner.max_expansions = budget;
      const World world(cut.map, cut.robot);
      const PlanResult early = HybridAStar(world, cut.planner).plan(plan_request(cut));
      EXPECT_LE(early.search.lower_bound, reference.path.metrics.cost + 1e-9) << budget;
    }
    ++compared;
  }
  std::printf("problems with a converged reference: %d\n", compared);
  EXPECT_GE(compared, 4);  // budgets in expansions: the same four every run
}

TEST(ProvenGap, MaxGapStopsOnceTheGapIsProvedAndTheProofHolds) {
  // An open field with a goal beside the start: without max_gap the search ends by its improvement budget with
  // the path proved within about 18 %; a proof of 25 % comes before that, and ends the search there.
  Scenario s;
  s.map = empty_map(20, 14);
  s.start = {5, 7, 0};
  s.goal = {9, 9, 0.5};
  s.planner.time_limit_ms = kNoTimeLimitMs;
  const PlanResult plain = plan_with_modes(s, kDefault);
  ASSERT_TRUE(plain.success);
  ASSERT_EQ(plain.stopped_by(), StopCause::improvement);
  ASSERT_LT(plain.gap, 0.25);
  s.planner.max_gap = 0.25;
  const PlanResult proved = plan_with_modes(s, kDefault);
  expect_valid_path(s, proved, s.planner);
  EXPECT_EQ(proved.search.stopped_by, StopCause::gap);
  EXPECT_LE(proved.gap, 0.25 + 1e-12);
  EXPECT_LT(proved.search.expansions, plain.search.expansions);
  // max_gap 1 accepts the first path: the search stops right after it.
  s.planner.max_gap = 1.0;
  const PlanResult first = plan_with_modes(s, kDefault);
  expect_valid_path(s, first, s.planner);
  EXPECT_EQ(first.search.stopped_by, StopCause::gap);
  EXPECT_EQ(first.search.expansions, first.search.first_expansions);
  // Deterministic: the same budgets give the same plan.
  const PlanResult again = plan_with_modes(s, kDefault);
  EXPECT_EQ(again.path.metrics.cost, first.path.metrics.cost);
  EXPECT_EQ(again.expansions, first.expansions);
  EXPECT_EQ(again.lower_bound, first.lower_bound);
}

TEST(ProvenGap, AConvergedPlanIsProvedTheBestPossible) {
  const Scenario s = straight_ahead(7.0);
  const PlanResult r = plan_with_modes(s, kAckermann);
  ASSERT_TRUE(r.search.converged);
  EXPECT_EQ(r.gap, 0.0);
  EXPECT_EQ(r.lower_bound, r.path.metrics.cost);
}

TEST(SearchQuality, TheImprovementBudgetStopsTheSearchAndIsNamed) {
  Scenario s;
  s.map = empty_map(14, 10);
  s.map.obstacles.push_back(RectObstacle{6, 0, 0.3, 6.5});
  s.start = {2, 2, 0};
  s.goal = {11, 2, M_PI};
  s.planner.improvement_ratio = 0.0;
  s.planner.improvement_min_expansions = 0;  // stop at the first path
  const PlanResult first = plan_with_modes(s, kAckermann);
  expect_valid_path(with_modes(s, kAckermann), first, s.planner);
  EXPECT_EQ(first.stopped_by(), StopCause::improvement);
  EXPECT_FALSE(first.search.converged);
  EXPECT_EQ(first.search.expansions, first.search.first_expansions);  // it stops right after the connecting node
  EXPECT_LT(first.search.lower_bound, first.path.metrics.cost);
  // With a larger budget the same search goes on from there: never costlier, and it reports its first path.
  s.planner.improvement_ratio = 4.0;
  s.planner.improvement_min_expansions = 2000;
  const PlanResult longer = plan_with_modes(s, kAckermann);
  expect_valid_path(with_modes(s, kAckermann), longer, s.planner);
  EXPECT_LE(longer.path.metrics.cost, first.path.metrics.cost);
  EXPECT_EQ(longer.first_expansions, first.first_expansions);
  EXPECT_NEAR(longer.first_cost, first.first_cost, 1e-12);
  EXPECT_GT(longer.search.expansions, first.search.expansions);
}

TEST(SearchQuality, TheAdmissibleReferenceConvergesAndTheDefaultComesClose) {
  // Around a wall into a goal turned a quarter: small enough for plain A* to run to the end (54 000 expansions).
  Scenario s;
  s.map = empty_map(8, 5);
  s.map.obstacles.push_back(RectObstacle{3.8, 0, 0.3, 2.6});
  s.start = {1.4, 1.4, 0};
  s.goal = {6.4, 1.4, M_PI / 2};
  s.planner.heuristic = HeuristicKind::admissible;
  s.planner.improvement_ratio = 1e9;  // run to the end
  const PlanResult r = plan_with_modes(s, kDefault);
  expect_valid_path(s, r, s.planner);
  ASSERT_TRUE(r.converged());
  EXPECT_EQ(r.search.lower_bound, r.search.best_cost);
  // The default planner searches the same graph in a weighted order and stops sooner. It can end up on either
  // side of the reference (the reference's closed cells are final too, so it is not a global optimum), but not
  // far from it.
  s.planner = PlannerConfig{};
  const PlanResult fast = plan_with_modes(s, kDefault);
  expect_valid_path(s, fast, s.planner);
  EXPECT_NEAR(fast.path.metrics.cost / r.path.metrics.cost, 1.0, 0.1);
  EXPECT_LT(fast.expansions * 10, r.expansions);
}

// ---- goal regions ---------------------------------------------------------------------------------------------

namespace {

/// A 16 × 10 m map with a wall, start facing east, goal beyond the wall.
Scenario region_problem() {
  Scenario s;
  s.name = "region";
  s.map = empty_map(16, 10);
  s.map.obstacles.push_back(RectObstacle{7, 0, 0.3, 6});
  s.start = {2, 2, 0};
  s.goal = {12, 2.5, -M_PI / 2};
  return s;
}

}  // namespace

// A region accepts every path the exact goal accepts, but the search explores it in another order, so its result
// is not always cheaper; a gross excess would mean the region's connections or bound are wrong.
TEST(GoalRegion, AnyHeadingEndsAtThePositionAndCostsAboutTheSameOrLess) {
  for (const std::vector<Mode>& modes : {kAckermann, kDefault}) {
    Scenario exact = with_modes(region_problem(), modes);
    Scenario any = exact;
    any.goal_tolerance.any_heading = true;
    const PlanResult e = plan_with_modes(exact, modes), a = plan_with_modes(any, modes);
    expect_valid_path(exact, e, exact.planner);
    expect_valid_path(any, a, any.planner);
    EXPECT_LE(a.path.metrics.cost, 1.1 * e.path.metrics.cost);
  }
}

TEST(GoalRegion, PositionAndHeadingTolerancesAreHonouredAndCostAboutTheSameOrLess) {
  const Scenario exact = region_problem();
  const PlanResult e = plan_with_modes(exact, kDefault);
  expect_valid_path(exact, e, exact.planner);
  for (const GoalTolerance& tol : {GoalTolerance{1.0, 0.0, false}, GoalTolerance{0.0, deg_to_rad(20), false},
                                   GoalTolerance{0.5, deg_to_rad(10), false}}) {
    Scenario region = exact;
    region.goal_tolerance = tol;
    const PlanResult r = plan_with_modes(region, kDefault);
    expect_valid_path(region, r, region.planner);  // ends inside the region
    EXPECT_LE(r.path.metrics.cost, 1.1 * e.path.metrics.cost) << tol.xy << " m, " << tol.heading << " rad";
  }
}

TEST(GoalRegion, AStartInsideTheRegionIsAlreadyThere) {
  Scenario s = region_problem();
  s.goal = {2.4, 2.1, 0.1};
  s.goal_tolerance = {0.5, deg_to_rad(10), false};
  const PlanResult r = plan_with_modes(s, kDefault);
  expect_valid_path(s, r, s.planner);
  EXPECT_EQ(r.path.metrics.length, 0.0);
  EXPECT_EQ(r.path.metrics.cost, 0.0);
  // Asking for another mode at the end costs one switch at rest.
  s.goal_mode = Mode::lateral;
  const PlanResult m = plan_with_modes(s, kDefault);
  expect_valid_path(s, m, s.planner);
  EXPECT_NEAR(m.path.metrics.cost, 0.75, 1e-12);
}

TEST(GoalRegion, AParallelFinishNeedsTheGoalToAcceptItsHeading) {
  // Goal 3 m to the left, heading 0.5° off the start's: parallel translation would end 0.5° off the goal, which an
  // exact goal refuses; with a 1° tolerance the 3 m translation is the cheapest finish.
  Scenario s;
  s.map = empty_map(10, 10);
  s.start = {5, 3, 0};
  s.goal = {5, 6, deg_to_rad(0.5)};
  const PlanResult exact = plan_with_modes(s, kDefault);
  expect_valid_path(s, exact, s.planner);
  s.goal_tolerance.heading = deg_to_rad(1.0);
  const PlanResult tolerant = plan_with_modes(s, kDefault);
  expect_valid_path(s, tolerant, s.planner);
  EXPECT_NEAR(tolerant.path.metrics.cost, 0.75 + 3.0, 1e-9);
  EXPECT_LT(tolerant.path.metrics.cost, exact.path.metrics.cost);
}
