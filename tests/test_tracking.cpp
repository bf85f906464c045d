// Closed-loop tracking (tracking/): closed forms (a straight line without disturbances tracks exactly up to the
// integration step; an arc at constant steer converges from a start off it; a push decays as the linearised law says),
// the switch points (the robot stands still while its wheels re-orient, never faster than φ̇max), determinism per
// seed, the collision flag and the clearance against brute force, bad options, the paper scenarios' targets, and
// planner.clearance keeping its margin.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "budgeted_scenario.hpp"
#include "planner_checks.hpp"
#include "quadsteer/io/scenario_json.hpp"
#include "quadsteer/plan/planner.hpp"
#include "quadsteer/tracking/tracker.hpp"
#include "quadsteer/trajectory/clearance.hpp"

using namespace quadsteer;
using namespace quadsteer::testing;
using namespace quadsteer::tracking;

namespace {

struct Fixture {
  World world;
  explicit Fixture(const MapSpec& map = empty_map(40.0, 20.0)) : world(map, RobotParams{}) {}
  const Robot& robot() const { return world.robot(); }
  trajectory::Trajectory trajectory(const Pose& start, Mode mode, std::vector<PathElement> elements) const {
    const Path p = make_path(start, mode, std::move(elements), robot(), CostModel(CostWeights{}, robot()));
    return trajectory::make_trajectory(p, world, {});
  }
};

TrackingOptions quiet() {
  TrackingOptions o;
  o.noise = NoiseLevel::none;
  return o;
}

const Pose kStart{5.0, 10.0, 0.0};

double max_abs_lateral_after(const TrackingResult& r, double t0) {
  double m = 0.0;
  for (const TrackingSample& s : r.samples)
    if (s.t >= t0) m = std::max(m, std::abs(s.error.lateral));
  return m;
}

}  // namespace

// ---- closed forms -------------------------------------------------------------------------------------------------

TEST(TrackingClosedForm, AStraightLineWithoutDisturbancesTracksUpToTheIntegrationStep) {
  const Fixture f;
  const auto tr = f.trajectory(kStart, Mode::ackermann, {MotionPiece::steered(f.robot(), Mode::ackermann, kStart, 1, 0.0, 8.0)});
  const TrackingResult r = track(tr, f.world, quiet());
  const TrackingMetrics& m = r.metrics;
  // No steering: the robot never leaves the line nor turns.
  EXPECT_EQ(m.overall.max_lateral, 0.0);
  EXPECT_EQ(m.overall.max_heading, 0.0);
  // The speed command is held over each step while the reference accelerates at a_max: the gap a step opens is at most
  // a_max·dt²/2, and the speed feedback closes it, so it never exceeds a few steps' worth.
  const double dt = 1.0 / r.options.rate, a = f.robot().params().a_max;
  EXPECT_LE(m.overall.max_longitudinal, a * dt * dt);
  EXPECT_LE(m.goal_position_error, 0.5 * a * dt * dt);
  EXPECT_TRUE(m.success);
  EXPECT_TRUE(m.settled);
  EXPECT_NEAR(m.completion_time, m.planned_time, 0.05);
  EXPECT_DOUBLE_EQ(m.planned_time, tr.metrics.execution_time);
}

TEST(TrackingClosedForm, AnArcAtConstantSteerConvergesFromAStartOffIt) {
  const Fixture f;
  const double phi = deg_to_rad(20.0);
  const auto tr =
      f.trajectory(kStart, Mode::ackermann, {MotionPiece::steered(f.robot(), Mode::ackermann, kStart, 1, phi, 6.0)});
  for (const double offset : {0.05, -0.05}) {
    TrackingOptions o = quiet();
    o.push = {true, 0.0, 0.0, offset, 0.0};
    const TrackingResult r = track(tr, f.world, o);
    EXPECT_NEAR(std::abs(r.samples.front().error.lateral), 0.05, 1e-9);
    EXPECT_LE(r.metrics.overall.max_lateral, 0.05 * 1.02) << "overshoot at " << offset;  // the steering lag's
    EXPECT_LT(max_abs_lateral_after(r, 3.0), 1e-3) << offset;  // after 3 s (under 2.5 m of travel)
    EXPECT_LT(r.metrics.goal_position_error, 2e-3) << offset;
    EXPECT_TRUE(r.metrics.success);
  }
}

TEST(TrackingClosedForm, APushDecaysAsTheLinearisedLawSays) {
  // On a straight line at v_ref with an instant steering actuator, the lateral error obeys e'' + k_θ e' + k_y e = 0 in
  // the distance travelled (Kanayama's law linearised); the defaults make it critically damped, e = e0 (1 + ks) e^(−ks)
  // with k = √k_y = k_θ / 2.
  const Fixture f;
  const auto tr = f.trajectory(kStart, Mode::ackermann, {MotionPiece::steered(f.robot(), Mode::ackermann, kStart, 1, 0.0, 14.0)});
  TrackingOptions o = quiet();
  o.steer_time_constant = 0.0;
  const double t_push = 5.0, e0 = 0.02;
  o.push = {true, t_push, 0.0, e0, 0.0};
  const TrackingResult r = track(tr, f.world, o);
  const double k = std::sqrt(o.gains.lateral);
  ASSERT_DOUBLE_EQ(k, o.gains.heading / 2.0);
  int compared = 0;
  for (const TrackingSample& s : r.samples) {
    if (s.t < t_push || s.t > t_push + 2.0) continue;
    const double travelled = s.t - t_push;  // at v_ref = 1 m/s, cruising
    const double expected = e0 * (1.0 + k * travelled) * std::exp(-k * travelled);
    EXPECT_NEAR(std::abs(s.error.lateral), expected, 0.1 * e0) << "t = " << s.t;
    ++compared;
  }
  EXPECT_GE(compared, 30);
  EXPECT_LT(max_abs_lateral_after(r, t_push + 2.0), 0.01 * e0);
}

// ---- switch points --------------------------------------------------------------------------------------------------

TEST(TrackingSwitch, TheRobotStandsStillWhileItsWheelsTurnAtMostAtTheirRate) {
  const Fixture f;
  const Robot& robot = f.robot();
  const MotionPiece a = MotionPiece::steered(robot, Mode::ackermann, kStart, 1, 0.0, 3.0);
  const MotionPiece b = MotionPiece::steered(robot, Mode::lateral, a.end(), 1, 0.0, 2.0);
  const MotionPiece c = MotionPiece::parallel(b.end(), deg_to_rad(135.0), 0.0, 2.0);
  const auto tr = f.trajectory(kStart, Mode::ackermann,
                               {a, ModeSwitch{a.end(), Mode::ackermann, Mode::lateral}, b,
                                ModeSwitch{b.end(), Mode::lateral, Mode::parallel}, c});
  ASSERT_GE(tr.segments.size(), 3u);
  for (const NoiseLevel noise : {NoiseLevel::none, NoiseLevel::moderate}) {
    TrackingOptions o = quiet();
    o.noise = noise;
    o.sample_period = 0.01;  // every control step
    const TrackingResult r = track(tr, f.world, o);
    EXPECT_EQ(r.metrics.switches, 2);
    EXPECT_GT(r.metrics.near_switches.steps, 0);
    const double rate = robot.params().max_steer_rate;
    for (std::size_t i = 1; i < r.samples.size(); ++i) {
      const TrackingSample &p = r.samples[i - 1], &s = r.samples[i];
      for (int w = 0; w < 4; ++w)
        ASSERT_LE(std::abs(angle_difference(s.actual[w], p.actual[w])), rate * (s.t - p.t) + 1e-9) << s.t;
    }
    for (std::size_t k = 1; k < tr.segments.size(); ++k) {
      const trajectory::TrajectorySegment& seg = tr.segments[k];
      ASSERT_GT(seg.drive.switches_before, 0);
      // From a step after the dwell begins (the robot has stopped: it stopped with the reference) to its end.
      const double from = seg.start_time + 0.05, to = seg.depart_time();
      const TrackingSample* first = nullptr;
      for (const TrackingSample& s : r.samples) {
        if (s.t < from || s.t > to) continue;
        if (!first) first = &s;
        EXPECT_LT((s.pose.position() - first->pose.position()).norm(), 1e-9) << "moved during the dwell at " << s.t;
        EXPECT_EQ(s.pose.theta, first->pose.theta);
      }
      ASSERT_NE(first, nullptr);
    }
    EXPECT_TRUE(r.metrics.success) << noise_name(noise);
    EXPECT_LT(r.metrics.overall.mean_lateral, 0.01);
  }
}

// ---- determinism, disturbances, options ----------------------------------------------------------------------------

TEST(TrackingDeterminism, ASeedGivesTheSameRunAndAnotherSeedAnother) {
  const Fixture f;
  const double phi = deg_to_rad(15.0);
  const auto tr = f.trajectory(kStart, Mode::ackermann, {MotionPiece::steered(f.robot(), Mode::ackermann, kStart, 1, phi, 5.0)});
  TrackingOptions o;
  o.seed = 7;
  const TrackingResult a = track(tr, f.world, o), b = track(tr, f.world, o);
  o.seed = 8;
  const TrackingResult c = track(tr, f.world, o);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  bool differs = false;
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    EXPECT_EQ(a.samples[i].pose.x, b.samples[i].pose.x);
    EXPECT_EQ(a.samples[i].pose.y, b.samples[i].pose.y);
    EXPECT_EQ(a.samples[i].actual, b.samples[i].actual);
    if (i < c.samples.size()) differs = differs || a.samples[i].pose.x != c.samples[i].pose.x;
  }
  EXPECT_TRUE(differs);
  EXPECT_EQ(a.steer_offsets, b.steer_offsets);
  EXPECT_NE(a.steer_offsets, c.steer_offsets);
  const TrackingResult none = track(tr, f.world, quiet());
  EXPECT_EQ(none.steer_offsets, (std::array<double, 4>{}));
}

TEST(TrackingDisturbances, TheGeneratorsMomentsAreThoseAsked) {
  SeededRandom random(3);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = random.normal();
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
  // The drifting value keeps its stationary σ and decorrelates over its correlation time.
  DriftingValue v(0.5, 0.2, 0.01, random);
  double s2 = 0, lag20 = 0, previous[20] = {};
  for (int i = 0; i < n; ++i) {
    const double x = v.advance(random);
    s2 += x * x;
    lag20 += x * previous[i % 20];
    previous[i % 20] = x;
  }
  EXPECT_NEAR(std::sqrt(s2 / n), 0.5, 0.03);
  EXPECT_NEAR(lag20 / s2, std::exp(-0.2 / 0.2), 0.05);  // the autocorrelation e^(−lag/τ) at lag = τ
}

TEST(TrackingOptionsCheck, OptionsOutsideTheirRangesAreRefusedByName) {
  const Fixture f;
  const auto tr = f.trajectory(kStart, Mode::ackermann, {MotionPiece::steered(f.robot(), Mode::ackermann, kStart, 1, 0.0, 1.0)});
  const auto refused = [&](TrackingOptions o, const std::string& name) {
    try {
      track(tr, f.world, o);
      ADD_FAILURE() << name << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  TrackingOptions o;
  o.rate = 5.0;
  refused(o, "tracking.rate");
  o = {};
  o.gains.lateral = -1.0;
  refused(o, "tracking.gains.lateral");
  o = {};
  o.sample_period = std::nan("");
  refused(o, "tracking.sample_period");
  o = {};
  o.push = {true, 1.0, 0.0, 0.0, 2.0};
  refused(o, "tracking.push.heading");
}

// ---- collision and clearance ----------------------------------------------------------------------------------------

TEST(TrackingCollision, ARobotPushedIntoAWallIsACollisionAndAFailure) {
  MapSpec map = empty_map(40.0, 20.0);
  map.obstacles.push_back(RectObstacle{4.0, 10.62, 8.0, 0.4});  // its cells (closed squares) from y = 10.6, 0.29 m above the footprint's left side
  const Fixture f(map);
  const auto tr = f.trajectory(kStart, Mode::ackermann, {MotionPiece::steered(f.robot(), Mode::ackermann, kStart, 1, 0.0, 5.0)});
  ASSERT_NEAR(tr.metrics.min_clearance, 0.6 - 0.31, 1e-9);
  TrackingOptions o = quiet();
  o.push = {true, 2.0, 0.0, 0.35, 0.0};
  const TrackingResult r = track(tr, f.world, o);
  EXPECT_TRUE(r.metrics.collision);
  EXPECT_NEAR(r.metrics.collision_time, 2.0, 1e-9);
  EXPECT_FALSE(r.metrics.success);
  EXPECT_EQ(r.metrics.min_clearance, 0.0);
  const TrackingResult calm = track(tr, f.world, quiet());
  EXPECT_FALSE(calm.metrics.collision);
  // The minimum clearance is no more than any recorded pose's exact clearance, and attained within a step of one.
  double brute = 1e9;
  for (const TrackingSample& s : calm.samples) brute = std::min(brute, trajectory::footprint_clearance(f.world.footprint(), s.pose));
  EXPECT_LE(calm.metrics.min_clearance, brute);
  EXPECT_NEAR(calm.metrics.min_clearance, brute, 1e-3);
  EXPECT_NEAR(calm.metrics.min_clearance, tr.metrics.min_clearance, 1e-3);
}

TEST(PlannerClearance, APlanKeepsItsClearanceOrSaysItCouldNot) {
  Scenario s;
  s.map = empty_map(20.0, 10.0);
  s.map.obstacles.push_back(RectObstacle{8.0, 0.0, 1.0, 4.5});
  s.map.obstacles.push_back(RectObstacle{8.0, 5.5, 1.0, 4.5});  // a 1 m gap for a 0.62 m robot
  s.start = {3.0, 5.0, 0.0};
  s.goal = {15.0, 5.0, 0.0};
  s.planner.time_limit_ms = kNoTimeLimitMs;
  s.planner.clearance = 0.1;
  const PlanResult kept = plan_scenario(s);
  ASSERT_TRUE(kept.success);
  EXPECT_EQ(kept.clearance, 0.1);
  ASSERT_TRUE(kept.trajectory);
  EXPECT_GE(kept.trajectory->metrics.min_clearance, 0.1 - 1e-9);  // measured against the true footprint
  expect_valid_path(s, kept, s.planner);
  const PlanResult touching_allowed = [&] {
    Scenario plain = s;
    plain.planner.clearance = 0.0;
    return plan_scenario(plain);
  }();
  ASSERT_TRUE(touching_allowed.success);
  EXPECT_EQ(touching_allowed.clearance, 0.0);
  EXPECT_LE(touching_allowed.path.metrics.cost, kept.path.metrics.cost + 1e-9);  // the margin can only cost
  // A start 5 cm from the map border lacks 0.1 m: the plan is made with the true footprint, and says so.
  s.start = {3.0, 0.31 + 0.05, 0.0};
  const PlanResult fallback = plan_scenario(s);
  ASSERT_TRUE(fallback.success);
  EXPECT_EQ(fallback.clearance, 0.0);
  EXPECT_LE(fallback.trajectory->metrics.min_clearance, 0.05 + 1e-9);  // no more than at the start
}

// ---- the paper's hardware figures on the paper's scenarios ----------------------------------------------------------

TEST(TrackingPaperScenarios, DefaultDisturbancesStayWithinThePapersHardwareErrors) {
  for (const char* name : {"env1-s1", "env1-s2", "env1-s3", "env2-s1", "env2-s2", "env2-s3"}) {
    const Scenario s = load_budgeted_scenario(std::string(QUADSTEER_SOURCE_DIR) + "/scenarios/" + name + ".json");
    const PlanResult plan = plan_scenario(s);
    ASSERT_TRUE(plan.success && plan.trajectory) << name;
    const World world(s.map, s.robot);
    const TrackingResult r = track(*plan.trajectory, world, TrackingOptions{});
    const TrackingMetrics& m = r.metrics;
    EXPECT_LE(m.overall.mean_lateral, 0.03) << name;
    EXPECT_LE(m.overall.mean_longitudinal, 0.05) << name;
    EXPECT_FALSE(m.collision) << name;
    EXPECT_LE(m.goal_position_error, 0.05) << name;
    EXPECT_TRUE(m.success) << name;
    int steps = 0;
    for (const ErrorStats& e : m.per_mode) steps += e.steps;
    EXPECT_EQ(steps, m.overall.steps) << name;
    EXPECT_GE(m.completion_time, m.planned_time) << name;
  }
}
