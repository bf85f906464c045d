// The trajectory back-end (trajectory/): closed-form times of simple motions, the smoother's guarantees (end poses
// fixed, curvature within the mode's limit, parallel keeps its heading, no collision against the exact obstacle
// shapes), the limits every sample keeps (finite differences), the samples' kinematic consistency (integrating the
// body velocities reproduces the poses), execution time never above the raw path's, determinism, and the exact
// clearance against brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "budgeted_scenario.hpp"
#include "planner_checks.hpp"
#include "quadsteer/io/scenario_json.hpp"
#include "quadsteer/plan/planner.hpp"
#include "quadsteer/trajectory/clearance.hpp"
#include "quadsteer/trajectory/trajectory.hpp"

using namespace quadsteer;
using namespace quadsteer::testing;
using namespace quadsteer::trajectory;

namespace {

/// The time to drive `d` metres from rest to rest at most at v, accelerating and braking at a: a trapezoid, or a
/// triangle when d is too short to reach v.
double rest_to_rest(double d, double v, double a) {
  return d >= v * v / a ? d / v + v / a : 2.0 * std::sqrt(d / a);
}

MapSpec open_map(double width = 40.0, double height = 20.0) {
  MapSpec m;
  m.width = width;
  m.height = height;
  m.resolution = 0.05;
  return m;
}

struct Fixture {
  World world;
  Fixture(const MapSpec& map = open_map(), const RobotParams& robot = {}) : world(map, robot) {}
  const Robot& robot() const { return world.robot(); }
  Path path(const Pose& start, Mode mode, std::vector<PathElement> elements) const {
    return make_path(start, mode, std::move(elements), robot(), CostModel(CostWeights{}, robot()));
  }
};

TrajectoryOptions raw_options() {
  TrajectoryOptions o;
  o.smooth = false;
  return o;
}

const Pose kStart{5.0, 10.0, 0.0};

}  // namespace

// ---- closed forms ----------------------------------------------------------------------------------------

TEST(TrajectoryTime, AStraightLineTakesTheTrapezoidOrTriangleTime) {
  const Fixture f;
  for (const double d : {10.0, 3.0, 0.3, 0.01}) {
    const Path p = f.path(kStart, Mode::ackermann, {MotionPiece::steered(f.robot(), Mode::ackermann, kStart, 1, 0.0, d)});
    const Trajectory t = make_trajectory(p, f.world, {});
    EXPECT_NEAR(t.metrics.execution_time, rest_to_rest(d, 1.0, 2.0), 1e-12) << d;
    EXPECT_NEAR(t.metrics.max_speed, std::min(1.0, std::sqrt(2.0 * d)), 1e-12) << d;
    EXPECT_EQ(t.metrics.execution_time, t.metrics.raw_execution_time);
  }
}

TEST(TrajectoryTime, VMaxLimitsTheSpeedAndAnArcAtConstantSteerIsNoSlower) {
  const Fixture f;
  TrajectoryOptions o;
  o.v_max = 0.5;
  const double phi = f.robot().params().max_steer;
  const Path p = f.path(kStart, Mode::ackermann, {MotionPiece::steered(f.robot(), Mode::ackermann, kStart, -1, phi, 2.0)});
  const Trajectory t = make_trajectory(p, f.world, o);
  // The wheels stand straight at the start: a dwell while they turn to the arc's angles at φ̇max, then the arc
  // driven as a straight line would be.
  const WheelStates arc = f.robot().inverse_kinematics(Mode::ackermann, 0.0, phi);
  double turn = 0.0;
  for (const WheelState& w : arc) turn = std::max(turn, std::abs(w.angle));
  const double dwell = turn / f.robot().params().max_steer_rate;
  EXPECT_NEAR(t.segments.at(0).dwell, dwell, 1e-12);
  EXPECT_NEAR(t.metrics.execution_time, dwell + rest_to_rest(2.0, 0.5, 2.0), 1e-12);
  for (const TrajectorySample& s : t.samples) EXPECT_LE(std::abs(s.speed), 0.5 + 1e-12);
}

TEST(TrajectoryTime, ASwitchDwellsAsLongAsTheSlowestWheelOrTSwitch) {
  for (const double t_switch : {0.5, 0.1}) {
    RobotParams rp;
    rp.t_switch = t_switch;
    const Fixture f(open_map(), rp);
    const Path p = f.path(kStart, Mode::ackermann,
                          {ModeSwitch{kStart, Mode::ackermann, Mode::lateral},
                           MotionPiece::steered(f.robot(), Mode::lateral, kStart, 1, 0.0, 1.0)});
    const Trajectory t = make_trajectory(p, f.world, {});
    // Every wheel turns from 0 to ±90°: a quarter turn at 360 °/s is 0.25 s.
    const double expected = std::max(t_switch, (kPi / 2) / rp.max_steer_rate);
    ASSERT_EQ(t.segments.size(), 1u);
    EXPECT_NEAR(t.segments[0].dwell, expected, 1e-12) << t_switch;
    EXPECT_NEAR(t.metrics.execution_time, expected + rest_to_rest(1.0, 1.0, 2.0), 1e-12);
    // Halfway through the wheels' turn each wheel stands at 45°, turning at φ̇max, the robot at rest.
    const TrajectorySample mid = sample_at(t, f.robot(), 0.125);
    EXPECT_EQ(mid.phase, Phase::switch_mode);
    EXPECT_EQ(mid.speed, 0.0);
    for (const WheelSample& w : mid.wheels) {
      EXPECT_NEAR(std::abs(w.angle), kPi / 4, 1e-12);
      EXPECT_NEAR(std::abs(w.rate), rp.max_steer_rate, 1e-12);
    }
    // Once driving sideways, the robot moves to its right at the heading it had.
    const TrajectorySample end = t.samples.back();
    EXPECT_NEAR(end.pose.x, kStart.x, 1e-9);
    EXPECT_NEAR(end.pose.y, kStart.y - 1.0, 1e-9);
  }
}

TEST(TrajectoryTime, ASpinRotatesAtTheRimSpeedAfterTheWheelsTurnTangential) {
  const Fixture f;
  const RobotParams& rp = f.robot().params();
  const double yaw = kPi / 2;
  const Path p = f.path(kStart, Mode::ackermann,
                        {ModeSwitch{kStart, Mode::ackermann, Mode::spin}, MotionPiece::spin(f.robot(), kStart, yaw)});
  const Trajectory t = make_trajectory(p, f.world, {});
  // The wheels turn from straight to tangential to the wheel circle: FL at (L/2, W/2) rolls along (−W/2, L/2),
  // i.e. at atan(L/W) from the body's x axis modulo π, the same for every wheel by symmetry.
  const double tangential = std::atan2(rp.wheelbase, rp.track);
  const double turn = std::min(tangential, kPi - tangential);
  const double rim = yaw * 0.5 * std::hypot(rp.wheelbase, rp.track);
  EXPECT_NEAR(t.segments.at(0).dwell, std::max(rp.t_switch, turn / rp.max_steer_rate), 1e-12);
  EXPECT_NEAR(t.metrics.execution_time, t.segments[0].dwell + rest_to_rest(rim, rp.v_ref, rp.a_max), 1e-12);
  EXPECT_NEAR(angle_difference(t.samples.back().pose.theta, kStart.theta + yaw), 0.0, 1e-12);
  EXPECT_EQ(t.samples.back().pose.x, kStart.x);
}

TEST(TrajectoryTime, TheRawPathStopsAtASteerStepAndTurnsItsWheelsAtRest) {
  const Fixture f;
  const RobotParams& rp = f.robot().params();
  const MotionPiece straight = MotionPiece::steered(f.robot(), Mode::ackermann, kStart, 1, 0.0, 1.0);
  const MotionPiece arc = MotionPiece::steered(f.robot(), Mode::ackermann, straight.end(), 1, rp.max_steer, 1.0);
  const Path p = f.path(kStart, Mode::ackermann, {straight, arc});
  const Trajectory raw = make_trajectory(p, f.world, raw_options());
  // The inner front wheel steers most: tan φ₁ = L·t / (L − W·t), t = tan φmax (paper eq. 5).
  const double t = std::tan(rp.max_steer);
  const double inner = std::atan2(rp.wheelbase * t, rp.wheelbase - rp.track * t);
  EXPECT_NEAR(raw.metrics.execution_time, 2 * rest_to_rest(1.0, 1.0, 2.0) + inner / rp.max_steer_rate, 1e-12);
  EXPECT_EQ(raw.segments.at(0).smoothing, SmoothingStatus::disabled);
  // At its end the robot stands on the arc with the arc's wheel angles (not turning back as at the stop before it).
  const TrajectorySample& last = raw.samples.back();
  EXPECT_EQ(last.phase, Phase::drive);
  const WheelStates on_arc = f.robot().inverse_kinematics(Mode::ackermann, 0.0, rp.max_steer);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(wheel_turn(last.wheels[i].angle, on_arc[i].angle), 0.0, 1e-12) << i;
    EXPECT_EQ(last.wheels[i].rate, 0.0);
  }
  for (std::size_t i = 1; i < raw.samples.size(); ++i)
    for (int w = 0; w < 4; ++w)
      EXPECT_LE(std::abs(wheel_turn(raw.samples[i - 1].wheels[w].angle, raw.samples[i].wheels[w].angle)) /
                    (raw.samples[i].t - raw.samples[i - 1].t),
                rp.max_steer_rate * (1 + 1e-9))
          << i;
  // Smoothed, the steer ramps while moving: faster, and still no faster than 2 m at v_max from rest to rest.
  const Trajectory smooth = make_trajectory(p, f.world, {});
  EXPECT_EQ(smooth.segments.at(0).smoothing, SmoothingStatus::smoothed);
  EXPECT_LT(smooth.metrics.execution_time, raw.metrics.execution_time - 0.2);
  EXPECT_GT(smooth.metrics.execution_time, rest_to_rest(1.9, 1.0, 2.0));
  EXPECT_EQ(smooth.metrics.raw_execution_time, raw.metrics.execution_time);
}

TEST(TrajectoryTime, EveryWheelsAngleSlopeIsTheDerivativeOfItsInverseKinematics) {
  const Fixture f;
  for (const Mode mode : {Mode::ackermann, Mode::lateral}) {
    for (const int direction : {1, -1}) {
      DriveSegment seg;
      seg.mode = mode;
      seg.direction = direction;
      seg.curve = CurvatureCurve({0.0, 0.0}, 0.0, {CurveInterval{1.0, -1.5, 2.0, 0.0}});
      for (const double s : {0.1, 0.37, 0.5, 0.93}) {
        const std::array<double, 4> slopes = wheel_angle_slopes(seg, f.robot(), s, 0);
        const double h = 1e-6;
        const WheelStates a = wheels_at(seg, f.robot(), s - h, 0, 0.0), b = wheels_at(seg, f.robot(), s + h, 0, 0.0);
        for (int i = 0; i < 4; ++i)
          EXPECT_NEAR(slopes[i], wheel_turn(a[i].angle, b[i].angle) / (2 * h), 1e-6) << mode_name(mode) << " " << s;
        EXPECT_LE(std::abs(slopes[0]), max_wheel_angle_slope(seg, f.robot(), 0) + 1e-12);
      }
    }
  }
}

TEST(TrajectoryProfile, TimeAtDistanceInvertsTheProfile) {
  const Fixture f;
  const Path p = f.path(kStart, Mode::ackermann, {MotionPiece::steered(f.robot(), Mode::ackermann, kStart, 1, 0.0, 3.0)});
  const Trajectory t = make_trajectory(p, f.world, {});
  const SpeedProfile& profile = t.segments.at(0).profile;
  for (double tau = 0.0; tau <= profile.duration(); tau += 0.0371) {
    const ProfileState st = profile_state(profile, tau);
    EXPECT_NEAR(time_at_distance(profile, st.s), tau, 1e-9) << tau;
  }
}

// ---- clearance --------------------------------------------------------------------------------------------

namespace {

double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

/// Every occupied cell's square against the rectangle, edge by edge, and the map border.
double brute_force_clearance(const World& w, const Pose& pose) {
  const GridMap& map = w.map();
  const OrientedRect rect = w.footprint().footprint(pose);
  const auto corners = rect.corners();
  double best = 1e300;
  for (const Vec2& c : corners)
    best = std::min({best, c.x() - map.origin().x(), map.origin().x() + map.width() - c.x(), c.y() - map.origin().y(),
                     map.origin().y() + map.height() - c.y()});
  for (int r = 0; r < map.rows(); ++r)
    for (int q = 0; q < map.cols(); ++q) {
      if (!map.occupied(q, r)) continue;
      const AlignedBox box{map.grid_line_x(q), map.grid_line_y(r), map.grid_line_x(q + 1), map.grid_line_y(r + 1)};
      if (intersects(rect, box)) return 0.0;
      const std::array<Vec2, 4> sq{Vec2(box.x_min, box.y_min), Vec2(box.x_max, box.y_min), Vec2(box.x_max, box.y_max),
                                   Vec2(box.x_min, box.y_max)};
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          best = std::min(best, segment_distance(corners[i], sq[j], sq[(j + 1) % 4]));
          best = std::min(best, segment_distance(sq[i], corners[j], corners[(j + 1) % 4]));
        }
    }
  return std::max(best, 0.0);
}

}  // namespace

TEST(Clearance, IsTheBruteForceDistanceAndTheBoundNeverExceedsIt) {
  MapSpec m = open_map(8.0, 6.0);
  m.resolution = 0.1;
  m.obstacles = {RectObstacle{2.0, 2.0, 0.7, 0.4}, CircleObstacle{5.5, 3.5, 0.6}, RectObstacle{3.6, 4.6, 0.3, 0.9}};
  const World w(m, {});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(0.5, 7.5), y(0.5, 5.5), th(-kPi, kPi);
  int free = 0, touching = 0;
  for (int i = 0; i < 300; ++i) {
    const Pose p{x(rng), y(rng), th(rng)};
    const double exact = footprint_clearance(w.footprint(), p);
    EXPECT_NEAR(exact, brute_force_clearance(w, p), 1e-12) << p.x << " " << p.y << " " << p.theta;
    EXPECT_LE(clearance_lower_bound(w.footprint(), p), exact + 1e-12);
    // Asked for at most a bound, it returns the clearance when smaller, else the bound.
    EXPECT_EQ(footprint_clearance(w.footprint(), p, 0.05), std::min(exact, 0.05));
    (exact > 0 ? free : touching)++;
  }
  EXPECT_GT(free, 50);
  EXPECT_GT(touching, 20);
}

// ---- every scenario ----------------------------------------------------------------------------------------

namespace {

std::vector<std::string> scenario_names() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(std::string(QUADSTEER_SOURCE_DIR) + "/scenarios"))
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

struct Planned {
  Scenario scenario;
  std::unique_ptr<World> world;
  PlanResult result;
};

/// The scenario's plan, refined as by default or (`refine` false) the searched path as it is.
const Planned& planned(const std::string& name, bool refine = true) {
  static std::map<std::pair<std::string, bool>, std::unique_ptr<Planned>> cache;
  auto& p = cache[{name, refine}];
  if (!p) {
    p = std::make_unique<Planned>();
    p->scenario = load_budgeted_scenario(std::string(QUADSTEER_SOURCE_DIR) + "/scenarios/" + name + ".json");
    p->scenario.planner.refine = refine;
    p->world = std::make_unique<World>(p->scenario.map, p->scenario.robot);
    p->result = plan_scenario(p->scenario);
  }
  return *p;
}

bool is_paper_scenario(const std::string& name) { return name.rfind("env", 0) == 0; }

}  // namespace

class ScenarioTrajectory : public ::testing::TestWithParam<std::string> {};

TEST_P(ScenarioTrajectory, StartsAtTheStartEndsAtTheGoalAndKeepsEveryLimit) {
  const Planned& p = planned(GetParam());
  ASSERT_TRUE(p.result.success);
  ASSERT_TRUE(p.result.trajectory);
  const Trajectory& t = *p.result.trajectory;
  const MotionLimits& lim = t.limits;
  const auto& x = t.samples;
  ASSERT_GE(x.size(), 2u);
  EXPECT_EQ(x.front().t, 0.0);
  EXPECT_EQ(x.back().t, t.metrics.execution_time);
  EXPECT_EQ(x.front().pose.x, p.result.path.start.x);
  EXPECT_EQ(x.front().pose.y, p.result.path.start.y);
  const Pose& goal = p.result.path.waypoints.back().pose;
  EXPECT_NEAR(x.back().pose.x, goal.x, 1e-9);
  EXPECT_NEAR(x.back().pose.y, goal.y, 1e-9);
  EXPECT_NEAR(angle_difference(x.back().pose.theta, goal.theta), 0.0, 1e-9);
  EXPECT_EQ(x.back().mode, p.result.path.waypoints.back().mode);
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_LE(std::abs(x[i].speed), lim.v_max * (1 + 1e-12)) << i;
    for (const WheelSample& w : x[i].wheels) EXPECT_LE(std::abs(w.rate), lim.steer_rate * (1 + 1e-9)) << i;
    if (i == 0) continue;
    const double dt = x[i].t - x[i - 1].t;
    ASSERT_GT(dt, 0.0) << i;
    EXPECT_LE(dt, t.sample_period + 1e-9);
    // Finite differences: they average the derivative over the interval, so they keep its bound.
    EXPECT_LE(std::abs(std::abs(x[i].speed) - std::abs(x[i - 1].speed)) / dt, lim.a_max * (1 + 1e-9) + 1e-9) << i;
    for (int w = 0; w < 4; ++w)
      EXPECT_LE(std::abs(wheel_turn(x[i - 1].wheels[w].angle, x[i].wheels[w].angle)) / dt,
                lim.steer_rate * (1 + 1e-9) + 1e-12 / dt)
          << "sample " << i << " wheel " << w;
  }
}

TEST_P(ScenarioTrajectory, TheRobotIsAtRestAtEveryCuspAndSwitch) {
  const Planned& p = planned(GetParam());
  const Trajectory& t = *p.result.trajectory;
  int checked = 0;
  for (const TrajectorySegment& seg : t.segments) {
    for (const double when : {seg.start_time, seg.depart_time(), seg.end_time}) {
      const auto at = std::find_if(t.samples.begin(), t.samples.end(),
                                   [&](const TrajectorySample& s) { return std::abs(s.t - when) <= 1e-9; });
      ASSERT_NE(at, t.samples.end()) << "no sample at " << when;
      EXPECT_EQ(at->speed, 0.0) << when;
      EXPECT_EQ(at->twist.vx, 0.0);
      EXPECT_EQ(at->twist.vy, 0.0);
      EXPECT_EQ(at->twist.omega, 0.0);
      for (const WheelSample& w : at->wheels) EXPECT_EQ(w.speed, 0.0) << when;
      ++checked;
    }
    // The dwell before a segment with a switch lasts at least t_switch per switch.
    EXPECT_GE(seg.dwell, p.scenario.robot.t_switch * seg.drive.switches_before - 1e-12);
  }
  EXPECT_GE(checked, 3);
}

TEST_P(ScenarioTrajectory, IntegratingTheBodyVelocitiesReproducesThePoses) {
  const Planned& p = planned(GetParam());
  const Trajectory& t = *p.result.trajectory;
  const Robot robot(p.scenario.robot);
  // Composite Simpson's rule over each sample interval (eight sub-intervals, states from sample_at), in the world
  // frame: the velocities are continuous but kink where the curvature's slope or the acceleration changes.
  const auto world_velocity = [](const TrajectorySample& s) {
    const double c = std::cos(s.pose.theta), n = std::sin(s.pose.theta);
    return Eigen::Vector3d(c * s.twist.vx - n * s.twist.vy, n * s.twist.vx + c * s.twist.vy, s.twist.omega);
  };
  Eigen::Vector3d pose(t.samples[0].pose.x, t.samples[0].pose.y, t.samples[0].pose.theta);
  double worst = 0.0, worst_heading = 0.0;
  constexpr int kSubSteps = 8;
  for (std::size_t i = 1; i < t.samples.size(); ++i) {
    const TrajectorySample& b = t.samples[i];
    const double t0 = t.samples[i - 1].t, h = (b.t - t0) / kSubSteps;
    for (int k = 0; k < kSubSteps; ++k) {
      const double a = t0 + k * h;
      pose += h / 6.0 *
              (world_velocity(sample_at(t, robot, a)) + 4.0 * world_velocity(sample_at(t, robot, a + 0.5 * h)) +
               world_velocity(k + 1 == kSubSteps ? b : sample_at(t, robot, a + h)));
    }
    worst = std::max(worst, std::hypot(pose.x() - b.pose.x, pose.y() - b.pose.y));
    worst_heading = std::max(worst_heading, std::abs(angle_difference(pose.z(), b.pose.theta)));
  }
  EXPECT_LT(worst, 1e-4) << "m over " << t.metrics.length << " m";
  EXPECT_LT(worst_heading, 1e-4);
}

TEST_P(ScenarioTrajectory, SmoothingKeepsTheEndPosesTheCurvatureLimitAndTheParallelHeading) {
  const Planned& p = planned(GetParam());
  const Trajectory& t = *p.result.trajectory;
  const SegmentedPath raw = split_into_segments(p.result.path);
  std::size_t driven = 0;
  for (const TrajectorySegment& seg : t.segments) {
    if (seg.in_place) continue;
    ASSERT_LT(driven, raw.segments.size());
    const DriveSegment& before = raw.segments[driven++];
    const DriveSegment& d = seg.drive;
    EXPECT_EQ(d.start_pose.x, before.start_pose.x);
    EXPECT_EQ(d.start_pose.y, before.start_pose.y);
    EXPECT_EQ(d.start_pose.theta, before.start_pose.theta);
    EXPECT_EQ(d.end_pose.x, before.end_pose.x);
    EXPECT_EQ(d.end_pose.theta, before.end_pose.theta);
    const Robot robot(p.scenario.robot);
    const Pose end = pose_at(d, robot, d.length(robot));
    EXPECT_NEAR(end.x, before.end_pose.x, 1e-9);
    EXPECT_NEAR(end.y, before.end_pose.y, 1e-9);
    EXPECT_NEAR(angle_difference(end.theta, before.end_pose.theta), 0.0, 1e-9);
    if (d.translates())
      for (const CurveInterval& in : d.curve.intervals()) {
        EXPECT_LE(std::abs(in.k0), seg.curvature_limit * (1 + 1e-12));
        EXPECT_LE(std::abs(in.k1), seg.curvature_limit * (1 + 1e-12));
      }
  }
  EXPECT_EQ(driven, raw.segments.size());
  for (const TrajectorySample& s : t.samples) {
    if (s.mode == Mode::parallel && s.phase == Phase::drive) {
      EXPECT_EQ(s.pose.theta, t.segments[static_cast<std::size_t>(s.segment)].drive.start_pose.theta);
    }
  }
}

TEST_P(ScenarioTrajectory, NoPoseOfTheTrajectoryTouchesAnObstacleShape) {
  const Planned& p = planned(GetParam());
  const Trajectory& t = *p.result.trajectory;
  const Robot robot(p.scenario.robot);
  for (std::size_t i = 0; i < t.segments.size(); ++i) {
    const DriveSegment& d = t.segments[i].drive;
    const double length = d.length(robot);
    const int n = std::max(1, static_cast<int>(std::ceil(length / 0.01)));
    for (int k = 0; k <= n; ++k)
      expect_footprint_free(p.scenario, pose_at(d, robot, length * k / n),
                            "segment " + std::to_string(i) + " at " + std::to_string(length * k / n));
  }
  EXPECT_GE(t.metrics.min_clearance, 0.0);
}

TEST_P(ScenarioTrajectory, IsNoSlowerThanTheRawPathAndTheSameEveryTime) {
  const Planned& p = planned(GetParam());
  const Trajectory& t = *p.result.trajectory;
  EXPECT_LE(t.metrics.execution_time, t.metrics.raw_execution_time);
  const Trajectory raw = make_trajectory(p.result.path, *p.world, raw_options());
  EXPECT_EQ(raw.metrics.execution_time, t.metrics.raw_execution_time);
  const Trajectory again = make_trajectory(p.result.path, *p.world, p.scenario.trajectory);
  ASSERT_EQ(again.samples.size(), t.samples.size());
  for (std::size_t i = 0; i < t.samples.size(); ++i) {
    EXPECT_EQ(again.samples[i].t, t.samples[i].t);
    EXPECT_EQ(again.samples[i].pose.x, t.samples[i].pose.x);
    EXPECT_EQ(again.samples[i].wheels[0].angle, t.samples[i].wheels[0].angle);
  }
  const SegmentedPath split = split_into_segments(p.result.path);
  const bool steps = std::any_of(split.segments.begin(), split.segments.end(), [&](const DriveSegment& d) {
    return has_steer_steps(d, Robot(p.scenario.robot));
  });
  if (is_paper_scenario(GetParam()) && steps) {
    // A paper scenario whose path steps its steer somewhere: smoothing must gain time there.
    EXPECT_GE(t.metrics.smoothed_segments, 1) << GetParam();
    EXPECT_LT(t.metrics.execution_time, t.metrics.raw_execution_time) << GetParam();
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, ScenarioTrajectory, ::testing::ValuesIn(scenario_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

TEST(Smoothing, WhereEverySmoothedFormCollidesTheRawPieceStaysAndTheRestIsSmoothed) {
  // demo-rosmap's searched parallel segment passes within a millimetre of a wall: no smoothed form of the whole
  // segment is free, so the raw pieces there are kept (the robot stops at their ends) and the stretches around them
  // smoothed. (Refined, the segment keeps farther from the wall and is smoothed whole.)
  const Planned& p = planned("demo-rosmap", false);
  const Trajectory& t = *p.result.trajectory;
  ASSERT_EQ(t.segments.size(), 1u);
  const TrajectorySegment& seg = t.segments[0];
  EXPECT_EQ(seg.smoothing, SmoothingStatus::partly_smoothed);
  const DriveSegment raw = split_into_segments(p.result.path).segments.at(0);
  int kept = 0;  // intervals of the driven form that are raw pieces
  for (const CurveInterval& in : seg.drive.curve.intervals())
    kept += std::any_of(raw.curve.intervals().begin(), raw.curve.intervals().end(), [&](const CurveInterval& r) {
      return in.length == r.length && in.k0 == r.k0 && in.k1 == r.k1;
    });
  EXPECT_GE(kept, 1);
  EXPECT_LT(kept, seg.drive.curve.interval_count() / 2);
  EXPECT_LT(t.metrics.execution_time, t.metrics.raw_execution_time - 1.0);
  EXPECT_TRUE(segment_is_free(seg.drive, *p.world));
}
