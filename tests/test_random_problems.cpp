// Random planning problems: determinism (per problem, independent of generation order, anchored to the
// C++ standard's mt19937_64), and properties of every problem checked independently of the generator: map
// sides, start and goal free against the exact obstacle shapes, separation, field densities, kinds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "planner_checks.hpp"
#include "quadsteer/tools/random_problems.hpp"

using namespace quadsteer;
using quadsteer::testing::expect_footprint_free;

namespace {

void expect_same_obstacle(const Obstacle& a, const Obstacle& b, const std::string& where) {
  ASSERT_EQ(a.index(), b.index()) << where;
  if (const auto* r = std::get_if<RectObstacle>(&a)) {
    const auto& s = std::get<RectObstacle>(b);
    EXPECT_EQ(r->x, s.x) << where;
    EXPECT_EQ(r->y, s.y) << where;
    EXPECT_EQ(r->w, s.w) << where;
    EXPECT_EQ(r->h, s.h) << where;
  } else if (const auto* c = std::get_if<CircleObstacle>(&a)) {
    const auto& d = std::get<CircleObstacle>(b);
    EXPECT_EQ(c->x, d.x) << where;
    EXPECT_EQ(c->y, d.y) << where;
    EXPECT_EQ(c->r, d.r) << where;
  } else {
    const auto& p = std::get<PolygonObstacle>(a).points;
    const auto& q = std::get<PolygonObstacle>(b).points;
    ASSERT_EQ(p.size(), q.size()) << where;
    for (std::size_t i = 0; i < p.size(); ++i) {
      EXPECT_EQ(p[i].x(), q[i].x()) << where << " point " << i;
      EXPECT_EQ(p[i].y(), q[i].y()) << where << " point " << i;
    }
  }
}

void expect_same_pose(const Pose& a, const Pose& b, const std::string& where) {
  EXPECT_EQ(a.x, b.x) << where;
  EXPECT_EQ(a.y, b.y) << where;
  EXPECT_EQ(a.theta, b.theta) << where;
}

/// Every field that random_problem sets, compared exactly.
void expect_identical(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.map.width, b.map.width);
  EXPECT_EQ(a.map.height, b.map.height);
  EXPECT_EQ(a.map.resolution, b.map.resolution);
  EXPECT_EQ(a.map.origin.x(), b.map.origin.x());
  EXPECT_EQ(a.map.origin.y(), b.map.origin.y());
  ASSERT_EQ(a.map.obstacles.size(), b.map.obstacles.size());
  for (std::size_t i = 0; i < a.map.obstacles.size(); ++i)
    expect_same_obstacle(a.map.obstacles[i], b.map.obstacles[i], a.name + " obstacle " + std::to_string(i));
  expect_same_pose(a.start, b.start, a.name + " start");
  expect_same_pose(a.goal, b.goal, a.name + " goal");
  EXPECT_EQ(a.start_mode, b.start_mode);
  EXPECT_EQ(a.goal_mode, b.goal_mode);
}

bool same_obstacle(const Obstacle& a, const Obstacle& b) {
  if (a.index() != b.index()) return false;
  if (const auto* r = std::get_if<RectObstacle>(&a)) {
    const auto& s = std::get<RectObstacle>(b);
    return r->x == s.x && r->y == s.y && r->w == s.w && r->h == s.h;
  }
  if (const auto* c = std::get_if<CircleObstacle>(&a)) {
    const auto& d = std::get<CircleObstacle>(b);
    return c->x == d.x && c->y == d.y && c->r == d.r;
  }
  return std::get<PolygonObstacle>(a).points == std::get<PolygonObstacle>(b).points;
}

bool differ(const Scenario& a, const Scenario& b) {
  if (a.map.width != b.map.width || a.map.height != b.map.height || a.start.x != b.start.x || a.goal.x != b.goal.x ||
      a.map.obstacles.size() != b.map.obstacles.size())
    return true;
  for (std::size_t i = 0; i < a.map.obstacles.size(); ++i)
    if (!same_obstacle(a.map.obstacles[i], b.map.obstacles[i])) return true;
  return false;
}

/// Total obstacle area over map area, overlaps counted as often as they occur (the field's measure).
double summed_density(const Scenario& s) {
  double area = 0.0;
  for (const Obstacle& o : s.map.obstacles) {
    if (const auto* r = std::get_if<RectObstacle>(&o))
      area += r->w * r->h;
    else if (const auto* c = std::get_if<CircleObstacle>(&o))
      area += 3.14159265358979323846 * c->r * c->r;
    else
      ADD_FAILURE() << s.name << ": a field has only rectangles and circles";
  }
  return area / (s.map.width * s.map.height);
}

void expect_valid_problem(const Scenario& s, std::uint64_t seed, int index) {
  const std::string where = s.name;
  EXPECT_EQ(s.name, "sweep-" + std::to_string(seed) + "-" + std::to_string(index) + "-" +
                        std::string(kind_name(problem_kind(index))));
  EXPECT_FALSE(s.description.empty()) << where;
  EXPECT_GE(s.map.width, 10.0) << where;
  EXPECT_LE(s.map.width, 40.0) << where;
  EXPECT_GE(s.map.height, 10.0) << where;
  EXPECT_LE(s.map.height, 40.0) << where;
  EXPECT_EQ(s.map.resolution, 0.05) << where;
  EXPECT_EQ(s.map.origin.x(), 0.0) << where;
  EXPECT_EQ(s.map.origin.y(), 0.0) << where;
  EXPECT_TRUE(s.map.raster.empty()) << where;
  EXPECT_LT(s.map.obstacles.size(), 2000u) << where;
  EXPECT_EQ(s.start_mode, Mode::ackermann) << where;
  EXPECT_FALSE(s.goal_mode.has_value()) << where;
  // Free for the robot itself, and with the promised clearance (less a hair for rounding in the corners).
  expect_footprint_free(s, s.start, where + " start", 0.0);
  expect_footprint_free(s, s.goal, where + " goal", 0.0);
  expect_footprint_free(s, s.start, where + " start with clearance", kPoseClearance - 1e-6);
  expect_footprint_free(s, s.goal, where + " goal with clearance", kPoseClearance - 1e-6);
  EXPECT_GE(std::hypot(s.start.x - s.goal.x, s.start.y - s.goal.y), kMinProblemSeparation) << where;
  EXPECT_TRUE(std::isfinite(s.start.theta) && std::isfinite(s.goal.theta)) << where;
}

/// Start and goal free for the robot itself (no clearance promised) and at least the separation apart.
void expect_free_and_apart(const Scenario& s) {
  expect_footprint_free(s, s.start, s.name + " start", 0.0);
  expect_footprint_free(s, s.goal, s.name + " goal", 0.0);
  EXPECT_GE(std::hypot(s.start.x - s.goal.x, s.start.y - s.goal.y), kMinProblemSeparation) << s.name;
}

}  // namespace

// ---- Random ---------------------------------------------------------------------------------------------

TEST(Random, NextIsTheStandardMersenneTwister64) {
  // [rand.predef]: the 10000th consecutive invocation of a default-constructed std::mt19937_64 (seed 5489)
  // produces 9981545732273789042. This pins the engine, and with it every problem, on every platform.
  std::mt19937_64 standard;
  standard.discard(9999);
  EXPECT_EQ(standard(), 9981545732273789042ULL);
  Random r(5489);
  for (int i = 0; i < 9999; ++i) r.next();
  EXPECT_EQ(r.next(), 9981545732273789042ULL);
}

TEST(Random, UniformIsTheTop53BitsTimesTwoToTheMinus53) {
  Random r(5489);
  for (int i = 0; i < 9999; ++i) r.next();
  // The 10000th raw value is the standard's 9981545732273789042; its top 53 bits over 2^53:
  EXPECT_EQ(r.uniform(), static_cast<double>(9981545732273789042ULL >> 11) / 9007199254740992.0);
  // The same on other seeds, against the engine itself.
  for (std::uint64_t seed : {0ULL, 1ULL, 42ULL, 0xffffffffffffffffULL}) {
    std::mt19937_64 engine(seed);
    Random mine(seed);
    for (int i = 0; i < 100; ++i) {
      const std::uint64_t raw = engine();
      EXPECT_EQ(mine.uniform(), std::ldexp(static_cast<double>(raw >> 11), -53));
    }
  }
}

TEST(Random, UniformStaysInItsInterval) {
  Random r(7);
  double lowest = 1.0, highest = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    lowest = std::min(lowest, u);
    highest = std::max(highest, u);
    const double x = r.uniform(-2.5, 4.0);
    ASSERT_GE(x, -2.5);
    ASSERT_LT(x, 4.0);
  }
  EXPECT_LT(lowest, 1e-3);  // it spreads over the interval
  EXPECT_GT(highest, 1.0 - 1e-3);
  EXPECT_EQ(r.uniform(3.0, 3.0), 3.0);
  // Values just below 1 must not round up to hi.
  const double hi = 1.0 + 2 * std::numeric_limits<double>::epsilon();
  for (int i = 0; i < 1000; ++i) ASSERT_LT(r.uniform(1.0, hi), hi);
}

TEST(Random, IntegerHitsEveryValueOfASmallRangeAndNothingOutside) {
  Random r(11);
  std::vector<int> hits(8, 0);
  for (int i = 0; i < 16000; ++i) {
    const int k = r.integer(-3, 4);
    ASSERT_GE(k, -3);
    ASSERT_LE(k, 4);
    ++hits[static_cast<std::size_t>(k + 3)];
  }
  for (int h : hits) {  // 2000 expected each; a fair die lands far inside these bounds
    EXPECT_GT(h, 1700);
    EXPECT_LT(h, 2300);
  }
  EXPECT_EQ(r.integer(5, 5), 5);
  // The full int range must not overflow: over 1000 draws both signs appear, and both ends of a range at the top.
  int negative = 0, positive = 0, at_max = 0, below_max = 0;
  for (int i = 0; i < 1000; ++i) {
    const int k = r.integer(std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
    negative += k < 0;
    positive += k > 0;
    const int m = r.integer(std::numeric_limits<int>::max() - 1, std::numeric_limits<int>::max());
    ASSERT_GE(m, std::numeric_limits<int>::max() - 1);
    at_max += m == std::numeric_limits<int>::max();
    below_max += m == std::numeric_limits<int>::max() - 1;
  }
  EXPECT_GT(negative, 400);
  EXPECT_GT(positive, 400);
  EXPECT_GT(at_max, 400);
  EXPECT_GT(below_max, 400);
}

TEST(Random, ChanceZeroNeverOneAlwaysAndSameSeedSameStream) {
  Random r(3);
  for (int i = 0; i < 10000; ++i) {
    ASSERT_FALSE(r.chance(0.0));
    ASSERT_TRUE(r.chance(1.0));
  }
  int heads = 0;
  for (int i = 0; i < 10000; ++i) heads += r.chance(0.25);
  EXPECT_GT(heads, 2200);
  EXPECT_LT(heads, 2800);
  Random a(99), b(99), c(100);
  bool any_difference = false;
  for (int i = 0; i < 100; ++i) {
    const std::uint64_t x = a.next();
    EXPECT_EQ(x, b.next());
    any_difference |= x != c.next();
  }
  EXPECT_TRUE(any_difference);
}

// ---- kinds and determinism ------------------------------------------------------------------------------

TEST(RandomProblems, KindsCycleWithTheIndex) {
  EXPECT_EQ(kind_name(ProblemKind::parking), "parking");
  EXPECT_EQ(kind_name(ProblemKind::field), "field");
  EXPECT_EQ(kind_name(ProblemKind::corridor), "corridor");
  EXPECT_EQ(kind_name(ProblemKind::maze), "maze");
  const ProblemKind cycle[] = {ProblemKind::parking, ProblemKind::field, ProblemKind::corridor, ProblemKind::maze};
  for (int i = 0; i < 40; ++i) EXPECT_EQ(problem_kind(i), cycle[i % 4]) << i;
  for (int i = 0; i < 8; ++i) {
    const Scenario s = random_problem(5, i);
    const std::string suffix = "-" + std::string(kind_name(cycle[i % 4]));
    EXPECT_EQ(s.name.substr(s.name.size() - suffix.size()), suffix);
  }
}

TEST(RandomProblems, SameSeedAndIndexGiveIdenticalProblems) {
  for (int i = 0; i < 12; ++i) {
    SCOPED_TRACE(i);
    expect_identical(random_problem(2024, i), random_problem(2024, i));
  }
}

TEST(RandomProblems, DifferentIndexOrSeedGivesDifferentProblems) {
  for (int i = 0; i < 8; ++i) {
    EXPECT_TRUE(differ(random_problem(1, i), random_problem(1, i + 4))) << i;  // same kind, next index
    EXPECT_TRUE(differ(random_problem(1, i), random_problem(2, i))) << i;      // same kind, other seed
  }
  EXPECT_NE(problem_seed(1, 0), problem_seed(1, 1));
  EXPECT_NE(problem_seed(1, 0), problem_seed(2, 0));
}

TEST(RandomProblems, AProblemDoesNotDependOnTheOnesBeforeIt) {
  const int k = 37;
  const Scenario fresh = random_problem(77, k);
  for (int i = 0; i < k; ++i) random_problem(77, i);
  expect_identical(fresh, random_problem(77, k));
  // Nor on problems of other sweeps in between.
  random_problem(78, k);
  expect_identical(fresh, random_problem(77, k));
}

TEST(RandomProblems, RobotAndPlannerArePassedThrough) {
  RobotParams robot;
  robot.v_ref = 0.8;
  robot.t_switch = 0.3;
  PlannerConfig planner;
  planner.modes = {Mode::ackermann, Mode::parallel, Mode::spin};
  planner.theta_bins = 36;
  planner.time_limit_ms = 1234.0;
  const Scenario s = random_problem(3, 1, robot, planner);
  EXPECT_EQ(s.robot.v_ref, 0.8);
  EXPECT_EQ(s.robot.t_switch, 0.3);
  EXPECT_EQ(s.planner.modes, planner.modes);
  EXPECT_EQ(s.planner.theta_bins, 36);
  EXPECT_EQ(s.planner.time_limit_ms, 1234.0);
  EXPECT_EQ(s.start_mode, Mode::ackermann);
  // Without ackermann enabled the start mode is the first enabled one, so the scenario stays consistent.
  planner.modes = {Mode::lateral, Mode::parallel};
  EXPECT_EQ(random_problem(3, 1, robot, planner).start_mode, Mode::lateral);
}

// ---- properties of every problem ------------------------------------------------------------------------

TEST(RandomProblems, FirstTwoHundredOfTwoSeedsAreValid) {
  for (std::uint64_t seed : {1ULL, 0x5eed5eed5eedULL}) {
    std::set<int> kinds_seen;
    for (int i = 0; i < 200; ++i) {
      const Scenario s = random_problem(seed, i);
      expect_valid_problem(s, seed, i);
      kinds_seen.insert(static_cast<int>(problem_kind(i)));
      if (HasFatalFailure()) return;
    }
    EXPECT_EQ(kinds_seen.size(), 4u);
  }
}

TEST(RandomProblems, FieldDensitiesAreThreeToTwentyTwoPercent) {
  for (std::uint64_t seed : {1ULL, 0x5eed5eed5eedULL}) {
    double lowest = 1.0, highest = 0.0;
    for (int i = 1; i < 200; i += 4) {
      const Scenario s = random_problem(seed, i);
      ASSERT_EQ(problem_kind(i), ProblemKind::field);
      const double density = summed_density(s);
      EXPECT_GE(density, 0.03) << s.name;
      EXPECT_LE(density, 0.22) << s.name;
      lowest = std::min(lowest, density);
      highest = std::max(highest, density);
      for (const Obstacle& o : s.map.obstacles) {  // sizes as specified, wholly inside the map
        const AlignedBox b = bounding_box(o);
        EXPECT_GE(b.x_min, 0.0);
        EXPECT_GE(b.y_min, 0.0);
        EXPECT_LE(b.x_max, s.map.width);
        EXPECT_LE(b.y_max, s.map.height);
        if (const auto* r = std::get_if<RectObstacle>(&o)) {
          EXPECT_GE(std::min(r->w, r->h), 0.3);
          EXPECT_LE(std::max(r->w, r->h), 3.0);
        } else if (const auto* c = std::get_if<CircleObstacle>(&o)) {
          EXPECT_GE(c->r, 0.2);
          EXPECT_LE(c->r, 1.5);
        }
      }
    }
    EXPECT_LT(lowest, 0.08);  // the targets spread over the range
    EXPECT_GT(highest, 0.17);
  }
}

TEST(RandomProblems, ABiggerRobotStillGetsFreeStartsAndGoals) {
  RobotParams big;
  big.length = 1.6;
  big.width = 1.0;
  big.wheelbase = 1.1;
  big.track = 0.85;
  for (int i = 0; i < 24; ++i) {
    const Scenario s = random_problem(9, i, big);
    expect_free_and_apart(s);
    if (HasFatalFailure()) return;
  }
}

TEST(RandomProblems, AnUnusableRobotDoesNotThrow) {
  RobotParams none;
  none.length = 0.0;
  for (int i = 0; i < 4; ++i) {
    Scenario s;
    EXPECT_NO_THROW(s = random_problem(1, i, none));
    EXPECT_GE(s.map.width, 10.0);
  }
}

TEST(RandomProblems, ARobotTooBigForTheLayoutsGetsObstaclesClearedAroundItsPoses) {
  // A 6 m × 4 m robot: lots without a slot it fits, corridors narrower than it; the generator falls back
  // to clearing obstacles, and start and goal must still be free and apart.
  RobotParams huge;
  huge.length = 6.0;
  huge.width = 4.0;
  huge.wheelbase = 4.0;
  huge.track = 3.4;
  int cleared = 0;
  for (int i = 0; i < 8; ++i) {
    const Scenario s = random_problem(3, i, huge);
    expect_free_and_apart(s);
    if (HasFatalFailure()) return;
    cleared += s.description.find("removed") != std::string::npos;
  }
  EXPECT_GE(cleared, 1) << "the last resort is not exercised any more: pick a bigger robot";
}
