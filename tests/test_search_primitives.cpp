// The motion-primitive table and the arithmetic it rests on: primitives placed at a node by rotation must
// be the same steps, checked at the same poses, as MotionPiece's closed-form integration gives; the
// library-call-free angle helpers must give the library's values bit for bit; the shared timing loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>

#include "quadsteer/plan/planner.hpp"
#include "quadsteer/search/primitives.hpp"
#include "quadsteer/tools/benchmark.hpp"

using namespace quadsteer;

namespace {

/// 12 m × 12 m with a ring of walls and 25 random boxes: most random poses are near something.
MapSpec cluttered_map(unsigned seed) {
  MapSpec spec;
  spec.width = spec.height = 12.0;
  spec.resolution = 0.05;
  spec.obstacles = {RectObstacle{0, 0, 12, 0.2}, RectObstacle{0, 11.8, 12, 0.2}, RectObstacle{0, 0, 0.2, 12},
                    RectObstacle{11.8, 0, 0.2, 12}};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> where(0.5, 11.0), size(0.1, 1.2);
  for (int i = 0; i < 25; ++i) spec.obstacles.push_back(RectObstacle{where(rng), where(rng), size(rng), size(rng)});
  return spec;
}

/// `count` random node poses: positions uniform in [lo, hi]², headings in [−π, π).
std::vector<OrientedPose> random_nodes(int count, unsigned seed, double lo, double hi) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi), a(-kPi, kPi);
  std::vector<OrientedPose> nodes;
  for (int i = 0; i < count; ++i) nodes.push_back(OrientedPose::of({u(rng), u(rng), a(rng)}));
  return nodes;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// The reference normalize_angle: fmod, then one wrap.
double normalize_by_fmod(double a) {
  a = std::fmod(a, kTwoPi);
  if (a <= -kPi) a += kTwoPi;
  if (a > kPi) a -= kTwoPi;
  return a;
}

}  // namespace

TEST(NormalizeAngle, EqualsTheFmodDefinitionBitForBit) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> wide(-30.0, 30.0);
  std::vector<double> angles{0.0, -0.0, kPi, -kPi, kTwoPi, -kTwoPi, 2 * kTwoPi, -2 * kTwoPi, 3 * kPi, -3 * kPi,
                             std::nextafter(kTwoPi, 0.0), std::nextafter(kTwoPi, 10.0),
                             std::nextafter(2 * kTwoPi, 0.0), -std::nextafter(2 * kTwoPi, 0.0), 1e300, -1e-300};
  for (int i = 0; i < 200000; ++i) angles.push_back(wide(rng));
  for (double a : angles) ASSERT_TRUE(same_bits(normalize_angle(a), normalize_by_fmod(a))) << a;
  EXPECT_TRUE(std::isnan(normalize_angle(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(std::isnan(normalize_angle(std::numeric_limits<double>::infinity())));
}

TEST(SinCos, GivesTheValuesOfThePortableSinAndCos) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> a(-20.0, 20.0);
  for (int i = 0; i < 100000; ++i) {
    const double x = a(rng);
    double s, c;
    sin_cos(x, s, c);
    ASSERT_TRUE(same_bits(s, portable::sin(x)) && same_bits(c, portable::cos(x))) << x;
  }
}

TEST(OrientedPose, PlaceAgreesWithToWorld) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-5.0, 5.0), a(-kPi, kPi);
  for (int i = 0; i < 10000; ++i) {
    const Pose origin{u(rng), u(rng), a(rng)}, local{u(rng), u(rng), a(rng)};
    const OrientedPose placed = OrientedPose::of(origin).place(OrientedPose::of(local));
    const Pose expected = to_world(origin, local);
    ASSERT_NEAR(placed.pose.x, expected.x, 1e-12);
    ASSERT_NEAR(placed.pose.y, expected.y, 1e-12);
    ASSERT_NEAR(angle_difference(placed.pose.theta, expected.theta), 0.0, 1e-12);
    ASSERT_NEAR(placed.cos_theta, std::cos(expected.theta), 1e-12);
    ASSERT_NEAR(placed.sin_theta, std::sin(expected.theta), 1e-12);
  }
}

TEST(MotionPrimitives, PlacedStepsAreTheClosedFormSteps) {
  const World world(cluttered_map(1), RobotParams{});
  PlannerConfig config;
  const MotionPrimitives primitives(world, config);
  std::vector<const Primitive*> steps;
  int compared = 0;
  for (const OrientedPose& node : random_nodes(300, 6, 1.0, 11.0)) {
    for (Mode mode : kAllModes) {
      primitives.expand(mode, std::nullopt, steps);
      for (const Primitive* step : steps) {
        // The same step built directly at the node, as the planner built it before the table existed.
        const MotionPiece direct = [&] {
          const Motion& m = step->local.motion;
          switch (mode) {
            case Mode::ackermann:
            case Mode::lateral: return MotionPiece::steered(world.robot(), mode, node.pose, m.direction, m.steer, m.length);
            case Mode::parallel: return MotionPiece::parallel(node.pose, m.steer, 0.0, m.length);
            case Mode::spin: return MotionPiece::spin(world.robot(), node.pose, step->local.yaw_rate * m.length);
          }
          return MotionPiece{};
        }();
        const MotionPiece placed = step->placed_at(node);
        const int n = static_cast<int>(step->checks.size());
        for (int k = 0; k < n; ++k) {
          // checks[0] is the end, checks[k] the k-th of n equally spaced samples.
          const double s = k == 0 ? direct.length() : direct.length() * k / n;
          const Pose want = direct.pose_at(s), got = node.place(step->checks[k]).pose;
          ASSERT_NEAR(got.x, want.x, 1e-12);
          ASSERT_NEAR(got.y, want.y, 1e-12);
          ASSERT_NEAR(angle_difference(got.theta, want.theta), 0.0, 1e-12);
          const Pose from_piece = placed.pose_at(s);
          ASSERT_NEAR(from_piece.x, want.x, 1e-12);
          ASSERT_NEAR(from_piece.y, want.y, 1e-12);
          ++compared;
        }
        // The sampling is piece_is_free's: no footprint point moves more than a cell between two checks.
        EXPECT_LE(step->sweep / n, world.map().resolution() + 1e-12);
        EXPECT_EQ(placed.motion.mode, direct.motion.mode);
        EXPECT_EQ(placed.motion.direction, direct.motion.direction);
        EXPECT_DOUBLE_EQ(placed.motion.steer, direct.motion.steer);
        EXPECT_NEAR(angle_difference(placed.course, direct.course), 0.0, 1e-12);
      }
    }
  }
  EXPECT_GT(compared, 50000);  // 300 nodes × 42 steps × their samples
}

TEST(MotionPrimitives, StepIsFreeAgreesWithPieceIsFreeOnRandomNodes) {
  const World world(cluttered_map(2), RobotParams{});
  PlannerConfig config;
  const MotionPrimitives primitives(world, config);
  std::vector<const Primitive*> steps;
  int free_steps = 0, blocked_steps = 0;
  for (const OrientedPose& node : random_nodes(4000, 7, 0.3, 11.7)) {
    if (!world.footprint().is_free(node.pose)) continue;
    for (Mode mode : kAllModes) {
      primitives.expand(mode, std::nullopt, steps);
      for (const Primitive* step : steps) {
        const bool by_table = step_is_free(world.footprint(), *step, node);
        ASSERT_EQ(by_table, piece_is_free(world, step->placed_at(node))) << node.pose.x << " " << node.pose.y;
        (by_table ? free_steps : blocked_steps)++;
      }
    }
  }
  // Both outcomes were exercised many times.
  EXPECT_GT(free_steps, 10000);
  EXPECT_GT(blocked_steps, 1000);
}

namespace {

/// The piece's poses every `travel` metres of the farthest-moving footprint point (the centre's travel plus the
/// rotation at the circumscribed radius), the start and the end included, from MotionPiece::pose_at.
std::vector<Pose> poses_every(const World& world, const MotionPiece& piece, double travel) {
  const double sweep = (piece.translates ? piece.length() : 0.0) +
                       std::abs(piece.yaw_rate * piece.length()) * world.robot().circumscribed_radius();
  const int n = std::max(1, static_cast<int>(std::ceil(sweep / travel)));
  std::vector<Pose> poses;
  for (int k = 0; k <= n; ++k) poses.push_back(piece.pose_at(piece.length() * k / n));
  return poses;
}

/// The old contract, sampled: the end and the poses between spaced so that no footprint point moves more than a
/// map cell between two of them (and at a multiple of make_path's waypoint intervals). Pieces it accepts may
/// still clip a wall between two of its samples.
bool cell_spaced_samples_free(const World& world, const MotionPiece& piece) {
  const double sweep = (piece.translates ? piece.length() : 0.0) +
                       std::abs(piece.yaw_rate * piece.length()) * world.robot().circumscribed_radius();
  const int by_sweep = std::max(1, static_cast<int>(std::ceil(sweep / world.map().resolution() - 1e-9)));
  const double rate = std::max(std::abs(piece.yaw_rate), std::abs(piece.course_rate));
  const int waypoints =
      std::max(1, static_cast<int>(std::ceil(std::max(piece.length() / 0.05, piece.length() * rate / 0.05) - 1e-9)));
  const int n = waypoints * ((by_sweep + waypoints - 1) / waypoints);
  for (int k = 1; k <= n; ++k)
    if (!world.footprint().is_free(piece.pose_at(piece.length() * k / n))) return false;
  return true;
}

/// Whether the footprint at `p` grown by `r` on every side is free: the hull of the footprint with itself.
bool grown_footprint_free(const World& world, const Pose& p, double r) {
  const OrientedPose o = OrientedPose::of(p);
  return world.footprint().hull_is_free(o, o, r);
}

/// 12 m × 12 m at 0.1 m with 40 walls one cell thick, half of them along x: corners to clip everywhere.
MapSpec thin_walls_map(unsigned seed) {
  MapSpec spec;
  spec.width = spec.height = 12.0;
  spec.resolution = 0.1;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> where(0.5, 11.0), size(0.3, 2.0);
  for (int i = 0; i < 40; ++i) {
    const bool across = i % 2 == 0;
    spec.obstacles.push_back(RectObstacle{where(rng), where(rng), across ? size(rng) : 0.1, across ? 0.1 : size(rng)});
  }
  return spec;
}

/// Pieces of every kind the terminal connection builds (Reeds–Shepp arcs and lines of both steered modes,
/// parallel lines and arcs, spins), up to 4 m long, from `count` free random poses of `world`.
std::vector<MotionPiece> random_pieces(const World& world, int count, unsigned seed) {
  const Robot& robot = world.robot();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> length(0.05, 4.0), kappa(-1.7, 1.7), unit(0.0, 1.0);
  std::vector<MotionPiece> pieces;
  for (const OrientedPose& node : random_nodes(count, seed + 2, 0.5, 11.5)) {
    if (!world.footprint().is_free(node.pose)) continue;
    const double l = length(rng);
    pieces.push_back(MotionPiece::with_curvature(robot, Mode::ackermann, node.pose, unit(rng) < 0.5 ? 1 : -1, kappa(rng), l));
    pieces.push_back(MotionPiece::with_curvature(robot, Mode::lateral, node.pose, unit(rng) < 0.5 ? 1 : -1, 1.3 * kappa(rng), l));
    pieces.push_back(MotionPiece::parallel(node.pose, kTwoPi * unit(rng), unit(rng) < 0.5 ? 0.0 : 6.0 * (unit(rng) - 0.5), l));
    pieces.push_back(MotionPiece::spin(robot, node.pose, kTwoPi * (unit(rng) - 0.5)));
  }
  return pieces;
}

}  // namespace

TEST(PieceIsFree, AcceptsOnlyPiecesFreeAtEveryMillimetreAndRefusesOnlyPiecesThatComeWithinMillimetresOfAWall) {
  // Checked by brute force: every pose 1 mm of travel apart. An accepted piece is free at each of them; a refused
  // one collides at one of them, or passes within 3 mm of a wall (the certificate gives up on intervals below
  // 1 mm of travel, docs/collision.md).
  const World world(cluttered_map(4), RobotParams{});
  int free_pieces = 0, colliding = 0, grazing = 0;
  for (const MotionPiece& piece : random_pieces(world, 700, 9)) {
    const std::vector<Pose> fine = poses_every(world, piece, 1e-3);
    const bool accepted = piece_is_free(world, piece);
    const bool collides = std::any_of(fine.begin(), fine.end(), [&](const Pose& p) { return !world.footprint().is_free(p); });
    if (accepted) {
      ASSERT_FALSE(collides) << piece.start.x << " " << piece.start.y << " mode " << static_cast<int>(piece.motion.mode);
      ++free_pieces;
    } else if (collides) {
      ++colliding;
    } else {
      const bool near_wall = std::any_of(fine.begin(), fine.end(), [&](const Pose& p) {
        return !grown_footprint_free(world, p, 3e-3);
      });
      ASSERT_TRUE(near_wall) << piece.start.x << " " << piece.start.y << " mode " << static_cast<int>(piece.motion.mode);
      ++grazing;
    }
  }
  EXPECT_GT(free_pieces, 200);
  EXPECT_GT(colliding, 200);
  EXPECT_LE(grazing, free_pieces / 100);  // refusals without contact are rare
}

TEST(PieceIsFree, RefusesPiecesThatClipAWallBetweenTwoOfTheirSamples) {
  // Regression (issue 25): with samples a cell of travel apart, a corner could sweep across a cell between two of
  // them, and a thin wall could pass between two samples of a curve. Such pieces exist among random ones, and
  // each is refused now.
  int clipping = 0;
  for (unsigned seed : {5u, 6u, 7u}) {
    const World world(thin_walls_map(seed), RobotParams{});
    for (const MotionPiece& piece : random_pieces(world, 3000, 21 + seed)) {
      if (!cell_spaced_samples_free(world, piece)) continue;
      const std::vector<Pose> fine = poses_every(world, piece, 1e-3);
      if (std::all_of(fine.begin(), fine.end(), [&](const Pose& p) { return world.footprint().is_free(p); })) continue;
      ++clipping;
      ASSERT_FALSE(piece_is_free(world, piece)) << piece.start.x << " " << piece.start.y;
    }
  }
  std::printf("pieces clipping a wall between samples: %d\n", clipping);
  EXPECT_GE(clipping, 5);
}

TEST(StepIsFree, RefusesStepsThatClipAWallBetweenTwoOfTheirSamples) {
  // The search's own steps, on a map of thin walls one cell thick: a step whose checked poses are all free may
  // pass through such a wall's corner between two of them; every one found is refused, and a step refused without
  // touching comes within 3 mm of a wall.
  const World world(thin_walls_map(31), RobotParams{});
  PlannerConfig config;
  const MotionPrimitives primitives(world, config);
  std::vector<const Primitive*> steps;
  int clipping = 0, refused_only_near_walls = 0, accepted_steps = 0;
  for (const OrientedPose& node : random_nodes(6000, 33, 0.5, 11.5)) {
    if (!world.footprint().is_free(node.pose)) continue;
    for (Mode mode : kAllModes) {
      primitives.expand(mode, std::nullopt, steps);
      for (const Primitive* step : steps) {
        const MotionPiece piece = step->placed_at(node);
        const bool sampled = std::all_of(step->checks.begin(), step->checks.end(),
                                         [&](const OrientedPose& c) { return world.footprint().is_free(node.place(c)); });
        if (!sampled) continue;
        const std::vector<Pose> fine = poses_every(world, piece, 1e-3);
        const bool collides = std::any_of(fine.begin(), fine.end(), [&](const Pose& p) { return !world.footprint().is_free(p); });
        const bool accepted = step_is_free(world.footprint(), *step, node);
        if (collides) {
          ++clipping;
          ASSERT_FALSE(accepted) << node.pose.x << " " << node.pose.y << " " << node.pose.theta;
        } else if (!accepted) {
          const bool near_wall = std::any_of(fine.begin(), fine.end(), [&](const Pose& p) {
            return !grown_footprint_free(world, p, 3e-3);
          });
          ASSERT_TRUE(near_wall) << node.pose.x << " " << node.pose.y << " " << node.pose.theta;
          ++refused_only_near_walls;
        } else {
          ++accepted_steps;
        }
      }
    }
  }
  std::printf("steps clipping a wall between samples: %d, refused without contact: %d\n", clipping, refused_only_near_walls);
  EXPECT_GE(clipping, 5);
  EXPECT_LE(refused_only_near_walls, accepted_steps / 100);  // refusals without contact are rare
}

TEST(MotionPrimitives, ParallelKeepsOnlyDirectionsWithinTheSteerRateOfThePreviousOne) {
  const World world(cluttered_map(3), RobotParams{});
  PlannerConfig config;
  const MotionPrimitives primitives(world, config);
  std::vector<const Primitive*> steps;
  primitives.expand(Mode::parallel, std::nullopt, steps);
  EXPECT_EQ(static_cast<int>(steps.size()), config.parallel_directions);
  const double limit = RobotParams{}.max_steer_rate * RobotParams{}.dt;
  ASSERT_NEAR(rad_to_deg(limit), 72.0, 1e-9);  // Table I: 360°/s × 0.2 s
  // Rolling at 0.3 rad (17.2°), the 16 directions k·22.5° within 72° of it are −45°, −22.5°, 0°, 22.5°, 45°
  // and 67.5° (90° is 72.8° away, −67.5° is 84.7° away).
  const Motion previous{Mode::parallel, 1, 0.3, 0.1};
  primitives.expand(Mode::parallel, previous, steps);
  EXPECT_EQ(steps.size(), 6u);
  for (const Primitive* p : steps) EXPECT_LE(std::abs(angle_difference(p->local.motion.steer, 0.3)), limit + 1e-9);
  primitives.expand(Mode::spin, std::nullopt, steps);
  EXPECT_EQ(steps.size(), 2u);
}

TEST(TimePlans, TimesEachPlanAndKeepsTheFirstResult) {
  MapSpec map;
  map.width = map.height = 10.0;
  const World world(map, RobotParams{});
  const HybridAStar planner(world, PlannerConfig{});
  const PlanRequest request{{2, 2, 0}, Mode::ackermann, Goal{{7, 5, 1.0}, std::nullopt, {}}, false};
  const TimedPlans timed = time_plans(planner, request, 7);
  ASSERT_EQ(timed.times_ms.size(), 7u);
  for (double t : timed.times_ms) EXPECT_TRUE(std::isfinite(t) && t > 0.0);
  const PlanResult direct = planner.plan(request);
  ASSERT_TRUE(timed.first.success);
  EXPECT_EQ(timed.first.expansions, direct.expansions);
  EXPECT_EQ(timed.first.path.metrics.cost, direct.path.metrics.cost);
  EXPECT_THROW(time_plans(planner, request, 0), std::invalid_argument);
}

TEST(Median, OddEvenAndEmpty) {
  EXPECT_EQ(median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_EQ(median({}), 0.0);
}
