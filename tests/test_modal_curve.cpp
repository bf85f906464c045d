// Per-mode analytic curves, motion pieces and the cost function, against closed forms and kinematics.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "quadsteer/curves/modal_curve.hpp"
#include "quadsteer/kinematics/cost.hpp"
#include "quadsteer/path/path.hpp"

using namespace quadsteer;

namespace {

const Robot kRobot{};
const CostWeights kTable2{};
const double kRadiusAckermann = 0.68 / (2 * std::tan(M_PI / 6));
const double kRadiusLateral = 0.52 / (2 * std::tan(M_PI / 6));
const double kSpinRadius = std::sqrt(0.68 * 0.68 + 0.52 * 0.52) / 2;

ModalConnector connector() { return ModalConnector(kRobot, kTable2); }

Pose random_pose(std::mt19937& rng) {
  std::uniform_real_distribution<double> xy(-4, 4), th(-M_PI, M_PI);
  return {xy(rng), xy(rng), th(rng)};
}

void expect_pose_near(const Pose& a, const Pose& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(angle_difference(a.theta, b.theta), 0.0, tol);
}

/// Densely samples every piece; calls f(previous pose, pose, piece) for each small step.
template <class F>
void for_each_small_step(const ModalCurve& c, F f) {
  for (const MotionPiece& p : c.pieces) {
    const int n = std::max(2, static_cast<int>(p.length() / 0.002));
    Pose prev = p.pose_at(0);
    for (int k = 1; k <= n; ++k) {
      const Pose q = p.pose_at(p.length() * k / n);
      f(prev, q, p);
      prev = q;
    }
  }
}

}  // namespace

TEST(MotionPiece, AckermannArcMatchesTheCircleGeometry) {
  // Forward, full left steer, a quarter circle of radius R about (0, R): ends at (R, R, π/2).
  const double R = kRadiusAckermann;
  const MotionPiece p = MotionPiece::steered(kRobot, Mode::ackermann, {0, 0, 0}, 1, M_PI / 6, M_PI / 2 * R);
  expect_pose_near(p.end(), {R, R, M_PI / 2}, 1e-12);
  // Reverse with left steer: the heading turns clockwise and the centre moves back and to the left.
  const MotionPiece r = MotionPiece::steered(kRobot, Mode::ackermann, {0, 0, 0}, -1, M_PI / 6, M_PI / 2 * R);
  expect_pose_near(r.end(), {-R, R, -M_PI / 2}, 1e-12);
}

TEST(MotionPiece, LateralStepMovesToTheRight) {
  const MotionPiece p = MotionPiece::steered(kRobot, Mode::lateral, {1, 2, 0.3}, 1, 0.0, 0.2);
  expect_pose_near(p.end(), {1 + 0.2 * std::sin(0.3), 2 - 0.2 * std::cos(0.3), 0.3}, 1e-12);
  const MotionPiece q = MotionPiece::steered(kRobot, Mode::lateral, {0, 0, 0}, 1, M_PI / 6, M_PI / 2 * kRadiusLateral);
  // Right is forward; a left (counter-clockwise) arc about the virtual vehicle's ICR (R, 0) from (0,0,0).
  expect_pose_near(q.end(), {kRadiusLateral, -kRadiusLateral, M_PI / 2}, 1e-12);
}

TEST(MotionPiece, ParallelKeepsHeadingAndSpinKeepsPosition) {
  const MotionPiece p = MotionPiece::parallel({0, 0, 1.0}, M_PI / 2, 0.0, 2.0);
  expect_pose_near(p.end(), {2 * std::cos(1.0 + M_PI / 2), 2 * std::sin(1.0 + M_PI / 2), 1.0}, 1e-12);
  const MotionPiece s = MotionPiece::spin(kRobot, {3, 4, 0}, -M_PI / 2);
  expect_pose_near(s.end(), {3, 4, -M_PI / 2}, 1e-12);
  EXPECT_NEAR(s.length(), M_PI / 2 * kSpinRadius, 1e-12);
}

TEST(CostModel, StepCostsAreThePaperPerStepTerms) {
  const CostModel cost(kTable2, kRobot);
  const double phi = M_PI / 6;
  const MotionPiece straight = MotionPiece::steered(kRobot, Mode::ackermann, {}, 1, 0.0, 0.2);
  const MotionPiece left = MotionPiece::steered(kRobot, Mode::ackermann, {}, 1, phi, 0.2);
  const MotionPiece back = MotionPiece::steered(kRobot, Mode::ackermann, {}, -1, phi, 0.2);
  EXPECT_DOUBLE_EQ(cost.piece_cost(straight, std::nullopt), 0.2);
  EXPECT_DOUBLE_EQ(cost.piece_cost(left, std::nullopt), 0.2 + 1.0 * phi);
  EXPECT_DOUBLE_EQ(cost.piece_cost(left, straight.motion), 0.2 + phi + 1.0 * phi);  // + C_steer-change·|Δφ|
  // Reverse after forward left: + C_reverse + C_steer·φ + no steer change + C_direction-change.
  EXPECT_DOUBLE_EQ(cost.piece_cost(back, left.motion), 0.2 + 2.0 + phi + 1.0);
  // Parallel: no steer penalty, the steer-change applies to the wrapped direction change.
  const MotionPiece p1 = MotionPiece::parallel({}, 3.0, 0.0, 0.2), p2 = MotionPiece::parallel({}, -3.0, 0.0, 0.2);
  EXPECT_DOUBLE_EQ(cost.piece_cost(p1, std::nullopt), 0.2);
  EXPECT_NEAR(cost.piece_cost(p2, p1.motion), 0.2 + (2 * M_PI - 6.0), 1e-12);
  // Switch costs, Table I: 1.0, and 0.75 at the start.
  EXPECT_DOUBLE_EQ(cost.switch_cost(false), 1.0);
  EXPECT_DOUBLE_EQ(cost.switch_cost(true), 0.75);
}

TEST(AckermannCurve, QuarterTurnHasClosedFormLengthAndCost) {
  const double R = kRadiusAckermann;
  const ModalCurve c = connector().connect(Mode::ackermann, {0, 0, 0}, {R, R, M_PI / 2});
  ASSERT_TRUE(c.exists);
  EXPECT_NEAR(c.length, M_PI / 2 * R, 1e-9);
  // Full steer for the whole arc: length + (length/Δs)·C_steer·φmax, no junction terms from rest.
  EXPECT_NEAR(c.cost, c.length + c.length / 0.2 * (M_PI / 6), 1e-9);
  expect_pose_near(c.end(), {R, R, M_PI / 2}, 1e-9);
}

TEST(AckermannCurve, StraightReverseCostsTheReversePenaltyPerStep) {
  const ModalCurve c = connector().connect(Mode::ackermann, {0, 0, 0}, {-1.0, 0, 0});
  ASSERT_TRUE(c.exists);
  EXPECT_NEAR(c.length, 1.0, 1e-12);
  EXPECT_NEAR(c.cost, 1.0 + 5 * 2.0, 1e-9);  // five Δs steps, C_reverse = 2 each
}

TEST(LateralCurve, SidewaysGoalIsAStraightLateralMove) {
  const ModalCurve c = connector().connect(Mode::lateral, {0, 0, 0}, {0, -1.5, 0});
  ASSERT_TRUE(c.exists);
  EXPECT_NEAR(c.length, 1.5, 1e-12);
  EXPECT_NEAR(c.cost, 1.5, 1e-12);  // forward (to the right), straight: length only
  EXPECT_EQ(c.word, "S+");
  const ModalCurve left = connector().connect(Mode::lateral, {0, 0, 0}, {0, 1.5, 0});
  EXPECT_EQ(left.word, "S-");
  EXPECT_NEAR(left.cost, 1.5, 1e-12);  // moving left is lateral "reverse", but sideways has no preferred sense
}

TEST(LateralCurve, EverySampleMovesPerpendicularToItsHeading) {
  std::mt19937 rng(7);
  const ModalConnector conn = connector();
  for (int i = 0; i < 300; ++i) {
    const ModalCurve c = conn.connect(Mode::lateral, random_pose(rng), random_pose(rng));
    ASSERT_TRUE(c.exists);
    for_each_small_step(c, [](const Pose& a, const Pose& b, const MotionPiece&) {
      const double dx = b.x - a.x, dy = b.y - a.y, mid = a.theta + 0.5 * angle_difference(b.theta, a.theta);
      const double along = dx * std::cos(mid) + dy * std::sin(mid);
      EXPECT_NEAR(along, 0.0, 1e-9) << "motion has a component along the heading";
    });
  }
}

TEST(LateralCurve, LengthIsReedsSheppWithTheTrackRadiusInTheTurnedFrame) {
  std::mt19937 rng(11);
  const ModalConnector conn = connector();
  const rs::ReedsShepp lateral(kRadiusLateral);
  for (int i = 0; i < 200; ++i) {
    const Pose a = random_pose(rng), b = random_pose(rng);
    const Pose a90{a.x, a.y, a.theta - M_PI / 2}, b90{b.x, b.y, b.theta - M_PI / 2};
    EXPECT_NEAR(conn.length(Mode::lateral, a, b), lateral.distance(a90, b90), 1e-12);
    const ModalCurve c = conn.connect(Mode::lateral, a, b);
    EXPECT_NEAR(c.length, lateral.distance(a90, b90), 1e-9);
    expect_pose_near(c.end(), b, 1e-9);
  }
}

TEST(AckermannCurve, EverySampleMovesAlongItsHeadingWithBoundedCurvature) {
  std::mt19937 rng(5);
  const ModalConnector conn = connector();
  for (int i = 0; i < 100; ++i) {
    const Pose a = random_pose(rng), b = random_pose(rng);
    const ModalCurve c = conn.connect(Mode::ackermann, a, b);
    expect_pose_near(c.end(), b, 1e-9);
    for_each_small_step(c, [](const Pose& p, const Pose& q, const MotionPiece& piece) {
      const double dx = q.x - p.x, dy = q.y - p.y, mid = p.theta + 0.5 * angle_difference(q.theta, p.theta);
      EXPECT_NEAR(-dx * std::sin(mid) + dy * std::cos(mid), 0.0, 1e-9) << "sideways slip";
      const double ds = std::hypot(dx, dy);
      // A chord ds of a circle of radius ≥ R turns the heading by at most 2·asin(ds / 2R).
      EXPECT_LE(std::abs(angle_difference(q.theta, p.theta)), 2 * std::asin(std::min(1.0, ds / (2 * kRadiusAckermann))) + 1e-9);
      EXPECT_GT(piece.length(), 0.0);
    });
  }
}

TEST(ParallelCurve, FromRestIsTheStraightTranslationAndKeepsTheHeading) {
  const ModalConnector conn = connector();
  const double tolerance = deg_to_rad(1.0);  // a goal that accepts headings within 1°
  const ModalCurve c =
      conn.connect(Mode::parallel, {1, 1, 0.4}, {4, 5, 0.4 + deg_to_rad(0.5)}, std::nullopt, CurveChoice::shortest, tolerance);
  ASSERT_TRUE(c.exists);
  EXPECT_NEAR(c.length, 5.0, 1e-12);
  EXPECT_NEAR(c.cost, 5.0, 1e-12);
  EXPECT_EQ(c.word, "S");
  for_each_small_step(c, [](const Pose& a, const Pose& b, const MotionPiece&) { EXPECT_EQ(a.theta, 0.4); EXPECT_EQ(b.theta, 0.4); });
  EXPECT_NEAR(c.end().x, 4, 1e-12);
  EXPECT_NEAR(c.end().y, 5, 1e-12);
  EXPECT_FALSE(conn.connect(Mode::parallel, {1, 1, 0.4}, {4, 5, 0.4 + deg_to_rad(1.5)}, std::nullopt,
                            CurveChoice::shortest, tolerance).exists);
  EXPECT_TRUE(std::isinf(conn.length(Mode::parallel, {1, 1, 0.4}, {4, 5, 0.4 + deg_to_rad(1.5)}, tolerance)));
  // Without a tolerance the headings must agree: parallel never turns.
  EXPECT_FALSE(conn.connect(Mode::parallel, {1, 1, 0.4}, {4, 5, 0.4 + 1e-6}).exists);
  EXPECT_TRUE(conn.connect(Mode::parallel, {1, 1, 0.4}, {4, 5, 0.4}).exists);
}

TEST(ParallelCurve, RollingWheelsTurnThenGoStraightOnTheShortestSide) {
  const ModalConnector conn = connector();
  const double r = 1.0 / (2 * M_PI);
  // Rolling along +x (ψ = 0), target straight to the left at (0, 1): turn left a quarter, then straight.
  const Motion rolling{Mode::parallel, 1, 0.0, 0.2};
  const ModalCurve c = conn.connect(Mode::parallel, {0, 0, 0}, {0, 1, 0}, rolling);
  ASSERT_TRUE(c.exists);
  EXPECT_EQ(c.word, "CS");
  // Arc angle α with tangent from centre (0, r): α = π/2 + asin(r / |target − centre|) − … computed directly:
  const double d = 1.0 - r;                                   // centre (0, r) to target (0, 1)
  const double tangent = std::sqrt(d * d - r * r);
  const double alpha = M_PI / 2 + std::atan2(r, tangent);     // the course must overshoot vertical
  EXPECT_NEAR(c.length, r * alpha + tangent, 1e-9);
  EXPECT_NEAR(c.end().x, 0.0, 1e-9);
  EXPECT_NEAR(c.end().y, 1.0, 1e-9);
  EXPECT_EQ(c.end().theta, 0.0);
  // The course turn is charged as steer change: cost = length + C_steer-change·α.
  EXPECT_NEAR(c.cost, c.length + alpha, 1e-9);
}

TEST(SpinCurve, RotatesInPlaceWithTheWheelArcAsLength) {
  const ModalConnector conn = connector();
  const ModalCurve c = conn.connect(Mode::spin, {2, 3, 0.1}, {2, 3, 0.1 + 2.5});
  ASSERT_TRUE(c.exists);
  EXPECT_NEAR(c.length, 2.5 * kSpinRadius, 1e-12);
  EXPECT_NEAR(c.cost, 2.5 * kSpinRadius, 1e-12);
  expect_pose_near(c.end(), {2, 3, 2.6}, 1e-12);
  // The smaller way round: from 0 to 3π/2 is −π/2.
  EXPECT_NEAR(conn.connect(Mode::spin, {0, 0, 0}, {0, 0, 1.5 * M_PI}).length, M_PI / 2 * kSpinRadius, 1e-12);
  EXPECT_FALSE(conn.connect(Mode::spin, {0, 0, 0}, {0.01, 0, 1}).exists);
}

TEST(ModalCurve, CostEqualsTheCostOfTheSameMotionsAsAPath) {
  std::mt19937 rng(3);
  const ModalConnector conn = connector();
  for (int i = 0; i < 100; ++i) {
    const Pose a = random_pose(rng), b = random_pose(rng);
    for (Mode m : {Mode::ackermann, Mode::lateral}) {
      const ModalCurve c = conn.connect(m, a, b);
      std::vector<PathElement> elements(c.pieces.begin(), c.pieces.end());
      const Path path = make_path(a, m, elements, kRobot, conn.cost_model());
      EXPECT_NEAR(path.metrics.cost, c.cost, 1e-9);
      EXPECT_NEAR(path.metrics.length, c.length, 1e-9);
      expect_pose_near(path.waypoints.back().pose, b, 1e-9);
    }
  }
}
