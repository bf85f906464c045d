// The 4WIS wheel kinematics against closed forms: paper eqs. (3)–(5) and rigid-body motion.
#include <gtest/gtest.h>

#include <cmath>

#include "quadsteer/kinematics/robot.hpp"

using namespace quadsteer;

namespace {

const RobotParams kTable1{};
const double L = kTable1.wheelbase, W = kTable1.track;

std::vector<double> steer_sweep() {
  std::vector<double> phis;
  for (int k = -30; k <= 30; ++k) phis.push_back(deg_to_rad(k));  // 1° steps over ±φmax, including 0
  return phis;
}

Vec2 wheel_velocity(const WheelState& w) { return w.speed * Vec2(std::cos(w.angle), std::sin(w.angle)); }

/// Velocity of the body point p for the twist (vx, vy, ω): v + ω × p.
Vec2 rigid_velocity(const BodyTwist& t, const Vec2& p) { return {t.vx - t.omega * p.y(), t.vy + t.omega * p.x()}; }

void expect_twist(const BodyTwist& got, double vx, double vy, double omega) {
  EXPECT_NEAR(got.vx, vx, 1e-12);
  EXPECT_NEAR(got.vy, vy, 1e-12);
  EXPECT_NEAR(got.omega, omega, 1e-12);
}

}  // namespace

TEST(RobotParams, DefaultsAreTableOne) {
  EXPECT_DOUBLE_EQ(kTable1.length, 1.00);
  EXPECT_DOUBLE_EQ(kTable1.width, 0.62);
  EXPECT_DOUBLE_EQ(kTable1.wheelbase, 0.68);
  EXPECT_DOUBLE_EQ(kTable1.track, 0.52);
  EXPECT_DOUBLE_EQ(kTable1.max_steer, 30.0 * M_PI / 180.0);
  EXPECT_DOUBLE_EQ(kTable1.max_steer_rate, 2.0 * M_PI);
  EXPECT_DOUBLE_EQ(kTable1.v_ref, 1.0);
  EXPECT_DOUBLE_EQ(kTable1.dt, 0.2);
  EXPECT_DOUBLE_EQ(kTable1.t_switch, 0.5);
  EXPECT_DOUBLE_EQ(kTable1.a_max, 2.0);
}

TEST(Robot, DerivedQuantitiesMatchThePaper) {
  const Robot robot;
  EXPECT_DOUBLE_EQ(robot.step_length(), 0.2);
  const double tan30 = 1.0 / std::sqrt(3.0);
  EXPECT_NEAR(robot.max_curvature(Mode::ackermann), 2 * tan30 / 0.68, 1e-12);  // radius 0.5889 m
  EXPECT_NEAR(robot.max_curvature(Mode::lateral), 2 * tan30 / 0.52, 1e-12);    // radius 0.4503 m
  EXPECT_NEAR(1.0 / robot.max_curvature(Mode::ackermann), 0.5889, 1e-4);
  EXPECT_NEAR(1.0 / robot.max_curvature(Mode::lateral), 0.4503, 1e-4);
  EXPECT_NEAR(robot.max_curvature(Mode::parallel), 2 * M_PI, 1e-12);           // 360°/s at 1 m/s
  EXPECT_TRUE(std::isinf(robot.max_curvature(Mode::spin)));
  EXPECT_DOUBLE_EQ(robot.switch_cost(false), 1.0);   // 1.0·0.5 + 1²/2
  EXPECT_DOUBLE_EQ(robot.switch_cost(true), 0.75);   // acceleration part halved at the start
  EXPECT_NEAR(robot.wheel_circle_radius(), std::sqrt(0.68 * 0.68 + 0.52 * 0.52) / 2, 1e-15);
  EXPECT_DOUBLE_EQ(robot.inscribed_radius(), 0.31);
  EXPECT_NEAR(robot.circumscribed_radius(), std::sqrt(0.25 + 0.31 * 0.31), 1e-15);
}

TEST(Robot, WheelPositionsFollowEquationThree) {
  const Robot robot;
  const Vec2 expected[4] = {{L / 2, W / 2}, {L / 2, -W / 2}, {-L / 2, W / 2}, {-L / 2, -W / 2}};  // FL FR RL RR
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(robot.wheel_position(i).x(), expected[i].x()) << i;
    EXPECT_DOUBLE_EQ(robot.wheel_position(i).y(), expected[i].y()) << i;
  }
}

TEST(Robot, ModeNamesRoundTrip) {
  EXPECT_EQ(mode_name(Mode::ackermann), "ackermann");
  EXPECT_EQ(mode_name(Mode::lateral), "lateral");
  EXPECT_EQ(mode_name(Mode::parallel), "parallel");
  EXPECT_EQ(mode_name(Mode::spin), "spin");
  for (Mode m : kAllModes) EXPECT_EQ(mode_from_name(mode_name(m)), m);
  EXPECT_FALSE(mode_from_name("Ackermann").has_value());
  EXPECT_FALSE(mode_from_name("").has_value());
}

TEST(AckermannKinematics, WheelAnglesSatisfyTheCotangentEquations) {
  const Robot robot;
  for (double phi : steer_sweep()) {
    if (phi == 0.0) continue;
    const double v = 0.8;
    const WheelStates w = robot.inverse_kinematics(Mode::ackermann, v, phi);
    const double cot = 1.0 / std::tan(phi);
    EXPECT_NEAR(1.0 / std::tan(w[0].angle), cot - W / L, 1e-9) << phi;   // cot φ1 = cot φ − W/L
    EXPECT_NEAR(-1.0 / std::tan(w[2].angle), cot - W / L, 1e-9) << phi;  // −cot φ3
    EXPECT_NEAR(1.0 / std::tan(w[1].angle), cot + W / L, 1e-9) << phi;   // cot φ2 = cot φ + W/L
    EXPECT_NEAR(-1.0 / std::tan(w[3].angle), cot + W / L, 1e-9) << phi;
    EXPECT_NEAR(w[0].speed, v * std::tan(phi) / std::sin(w[0].angle), 1e-12) << phi;  // v1 = v tanφ / sin φ1
    EXPECT_NEAR(w[2].speed, w[0].speed, 1e-15);
    EXPECT_NEAR(w[1].speed, v * std::tan(phi) / std::sin(w[1].angle), 1e-12) << phi;
    EXPECT_NEAR(w[3].speed, w[1].speed, 1e-15);
  }
}

TEST(AckermannKinematics, StraightAheadHasNoSingularity) {
  const Robot robot;
  const WheelStates w = robot.inverse_kinematics(Mode::ackermann, 1.0, 0.0);
  for (const WheelState& s : w) {
    EXPECT_EQ(s.angle, 0.0);
    EXPECT_EQ(s.speed, 1.0);
  }
  const WheelStates r = robot.inverse_kinematics(Mode::ackermann, -0.5, 0.0);
  for (const WheelState& s : r) EXPECT_EQ(s.speed, -0.5);
}

TEST(AckermannKinematics, ForwardOfInverseTurnsAtTwoTanPhiOverL) {
  const Robot robot;
  for (double v : {1.0, -0.7}) {
    for (double phi : steer_sweep()) {
      const BodyTwist t = robot.forward_kinematics(robot.inverse_kinematics(Mode::ackermann, v, phi));
      expect_twist(t, v, 0.0, v * 2.0 * std::tan(phi) / L);
    }
  }
}

TEST(LateralKinematics, MotionIsPerpendicularToTheHeadingWithTrackAsWheelbase) {
  const Robot robot;
  for (double v : {1.0, -0.4}) {
    for (double phi : steer_sweep()) {
      const BodyTwist t = robot.forward_kinematics(robot.inverse_kinematics(Mode::lateral, v, phi));
      expect_twist(t, 0.0, -v, v * 2.0 * std::tan(phi) / W);  // v > 0 drives to the robot's right
    }
  }
}

TEST(LateralKinematics, WheelsPointSidewaysAndSatisfyTheSwappedCotangentEquations) {
  const Robot robot;
  for (double phi : steer_sweep()) {
    const WheelStates w = robot.inverse_kinematics(Mode::lateral, 1.0, phi);
    // Every wheel rolls toward the robot's right half-plane (angle in (−π, 0)); the inner wheels turn far
    // more than φ because the virtual vehicle's wheelbase W is shorter than its track L.
    for (const WheelState& s : w) {
      EXPECT_LT(s.angle, 0.0);
      EXPECT_GT(s.angle, -M_PI);
    }
    if (phi == 0.0) {
      for (const WheelState& s : w) EXPECT_NEAR(s.angle, -M_PI / 2, 1e-15);
      continue;
    }
    // In the virtual frame θ − π/2 the front axle is the body's right side: FR is its front-left wheel.
    const double cot = 1.0 / std::tan(phi);
    EXPECT_NEAR(1.0 / std::tan(w[1].angle + M_PI / 2), cot - L / W, 1e-9);
    EXPECT_NEAR(1.0 / std::tan(w[3].angle + M_PI / 2), cot + L / W, 1e-9);
  }
}

TEST(ParallelKinematics, TranslatesInTheSteeredDirectionWithoutYaw) {
  const Robot robot;
  for (int k = -180; k <= 180; k += 15) {
    const double phi = deg_to_rad(k);
    const WheelStates w = robot.inverse_kinematics(Mode::parallel, 0.9, phi);
    for (const WheelState& s : w) {
      EXPECT_NEAR(s.speed, 0.9, 1e-15);
      EXPECT_NEAR(std::cos(s.angle), std::cos(phi), 1e-12);
      EXPECT_NEAR(std::sin(s.angle), std::sin(phi), 1e-12);
    }
    const BodyTwist t = robot.forward_kinematics(w);
    expect_twist(t, 0.9 * std::cos(phi), 0.9 * std::sin(phi), 0.0);
  }
}

TEST(SpinKinematics, RotatesInPlaceWithWheelsAtPlusMinusAtanLOverW) {
  const Robot robot;
  const double a = std::atan(L / W);
  for (double v : {1.0, -0.3}) {
    const WheelStates w = robot.inverse_kinematics(Mode::spin, v, 0.0);
    EXPECT_NEAR(w[0].angle, -a, 1e-12);
    EXPECT_NEAR(w[1].angle, a, 1e-12);
    EXPECT_NEAR(w[2].angle, a, 1e-12);
    EXPECT_NEAR(w[3].angle, -a, 1e-12);
    for (const WheelState& s : w) EXPECT_NEAR(std::abs(s.speed), std::abs(v), 1e-12);
    const BodyTwist t = robot.forward_kinematics(w);
    expect_twist(t, 0.0, 0.0, v / (std::sqrt(L * L + W * W) / 2));
  }
}

TEST(WheelKinematics, EveryWheelMovesWithTheRigidBody) {
  const Robot robot;
  for (Mode mode : kAllModes) {
    for (double phi : steer_sweep()) {
      const WheelStates w = robot.inverse_kinematics(mode, 0.75, phi);
      const BodyTwist t = robot.forward_kinematics(w);
      for (int i = 0; i < 4; ++i) {
        const Vec2 expected = rigid_velocity(t, robot.wheel_position(i));
        const Vec2 got = wheel_velocity(w[i]);
        EXPECT_NEAR(got.x(), expected.x(), 1e-12) << mode_name(mode) << " phi=" << phi << " wheel " << i;
        EXPECT_NEAR(got.y(), expected.y(), 1e-12) << mode_name(mode) << " phi=" << phi << " wheel " << i;
        EXPECT_TRUE(std::isfinite(w[i].angle) && std::isfinite(w[i].speed));
      }
    }
  }
}

TEST(WheelKinematics, CommandedTwistIsRealisedByTheWheels) {
  const Robot robot;
  for (Mode mode : kAllModes) {
    for (double phi : steer_sweep()) {
      const BodyTwist want = robot.commanded_twist(mode, 0.6, phi);
      const BodyTwist got = robot.forward_kinematics(robot.inverse_kinematics(mode, 0.6, phi));
      expect_twist(got, want.vx, want.vy, want.omega);
    }
  }
}

TEST(WheelKinematics, NonDefaultGeometryKeepsTheTurningRadius) {
  RobotParams p;
  p.wheelbase = 1.2;
  p.track = 0.9;
  p.max_steer = deg_to_rad(45);
  const Robot robot(p);
  for (double deg : {-45.0, -20.0, 5.0, 44.0}) {
    const double phi = deg_to_rad(deg);
    const BodyTwist t = robot.forward_kinematics(robot.inverse_kinematics(Mode::ackermann, 1.0, phi));
    EXPECT_NEAR(1.0 / t.omega, 1.2 / (2 * std::tan(phi)), 1e-9);  // turning radius L/(2·tanφ)
  }
}
