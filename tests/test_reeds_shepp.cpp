// Reeds–Shepp: exactness of the end pose, closed-form lengths, symmetries, optimality against every word and
// against independent brute-force searches, and the sampling convention (docs/reeds-shepp.md).
#include "quadsteer/curves/reeds_shepp.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <stdexcept>
#include <set>
#include <string>
#include <vector>

namespace quadsteer::rs {
namespace {

constexpr double kPoseTolerance = 1e-9;  // metres and radians: the acceptance threshold
const double kRadii[] = {0.45, 0.589, 1.0, 3.0};

// --- Independent kinematics: the test's own closed-form integration, not the library's --------------------

/// Drives signed arc length `l` with signed curvature `kappa` (heading rate per metre of forward travel).
Pose drive(const Pose& p, double kappa, double l) {
  if (kappa == 0.0) return {p.x + l * std::cos(p.theta), p.y + l * std::sin(p.theta), p.theta};
  const double end_heading = p.theta + kappa * l;
  return {p.x + (std::sin(end_heading) - std::sin(p.theta)) / kappa,
          p.y - (std::cos(end_heading) - std::cos(p.theta)) / kappa, end_heading};
}

double kappa_of(Steer steer, double radius) {
  switch (steer) {
    case Steer::left: return 1.0 / radius;
    case Steer::right: return -1.0 / radius;
    case Steer::straight: return 0.0;
  }
  return 0.0;
}

Pose drive_path(Pose p, const Path& path, double radius) {
  for (int i = 0; i < path.count; ++i) p = drive(p, kappa_of(path.segments[i].steer, radius), path.segments[i].length);
  return p;
}

double position_error(const Pose& a, const Pose& b) { return std::hypot(a.x - b.x, a.y - b.y); }
double heading_error(const Pose& a, const Pose& b) { return std::fabs(angle_difference(a.theta, b.theta)); }

::testing::AssertionResult pose_near(const Pose& actual, const Pose& expected, double tol) {
  const double dp = position_error(actual, expected), dh = heading_error(actual, expected);
  if (dp <= tol && dh <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "pose (" << actual.x << ", " << actual.y << ", " << actual.theta
                                       << ") vs (" << expected.x << ", " << expected.y << ", " << expected.theta
                                       << "): position error " << dp << ", heading error " << dh;
}
#define EXPECT_POSE_NEAR(actual, expected, tol) EXPECT_TRUE(pose_near((actual), (expected), (tol)))

// --- Random poses (fixed seeds) -----------------------------------------------------------------------------

struct PoseSource {
  explicit PoseSource(unsigned seed, double half_width = 10.0) : rng(seed), position(-half_width, half_width) {}
  Pose next() { return {position(rng), position(rng), heading(rng)}; }
  std::mt19937_64 rng;
  std::uniform_real_distribution<double> position;
  std::uniform_real_distribution<double> heading{-kPi, kPi};
};

/// The 48 words of Reeds & Shepp (LaValle, Planning Algorithms, Fig. 15.10), written out independently.
const std::set<std::string>& all_48_words() {
  static const std::set<std::string> words = {
      // CSC
      "L+S+L+", "L-S-L-", "R+S+R+", "R-S-R-", "L+S+R+", "L-S-R-", "R+S+L+", "R-S-L-",
      // C|C|C, C|CC, CC|C
      "L+R-L+", "L-R+L-", "R+L-R+", "R-L+R-", "L+R-L-", "L-R+L+", "R+L-R-", "R-L+R+",
      "L+R+L-", "L-R-L+", "R+L+R-", "R-L-R+",
      // CCu|CuC, C|CuCu|C
      "L+R+L-R-", "L-R-L+R+", "R+L+R-L-", "R-L-R+L+", "L+R-L-R+", "L-R+L+R-", "R+L-R-L+", "R-L+R+L-",
      // C|C(π/2)SC
      "L+R-S-L-", "L-R+S+L+", "R+L-S-R-", "R-L+S+R+", "L+R-S-R-", "L-R+S+R+", "R+L-S-L-", "R-L+S+L+",
      // CSC(π/2)|C
      "L+S+R+L-", "L-S-R-L+", "R+S+L+R-", "R-S-L-R+", "L+S+L+R-", "L-S-L-R+", "R+S+R+L-", "R-S-R-L+",
      // C|C(π/2)SC(π/2)|C
      "L+R-S-L-R+", "L-R+S+L+R-", "R+L-S-R-L+", "R-L+S+R+L-"};
  return words;
}

// --- End pose ------------------------------------------------------------------------------------------------

TEST(ReedsShepp, SampledPathEndsAtGoal) {
  for (const double radius : kRadii) {
    const ReedsShepp rs(radius);
    PoseSource poses(7);
    for (int i = 0; i < 10000; ++i) {
      const Pose from = poses.next(), to = poses.next();
      const Path path = rs.shortest(from, to);
      const std::vector<Sample> samples = sample(from, path, radius, 0.5);
      ASSERT_FALSE(samples.empty());
      EXPECT_EQ(samples.front().pose.x, from.x);
      EXPECT_EQ(samples.front().pose.y, from.y);
      EXPECT_EQ(samples.front().pose.theta, from.theta);
      EXPECT_POSE_NEAR(samples.back().pose, to, kPoseTolerance) << "radius " << radius << " pair " << i;
      EXPECT_NEAR(samples.back().s, path.length, 1e-9);
    }
  }
}

TEST(ReedsShepp, PathReachesGoalByIndependentIntegration) {
  for (const double radius : kRadii) {
    const ReedsShepp rs(radius);
    PoseSource poses(8);
    for (int i = 0; i < 10000; ++i) {
      const Pose from = poses.next(), to = poses.next();
      EXPECT_POSE_NEAR(drive_path(from, rs.shortest(from, to), radius), to, kPoseTolerance);
    }
  }
}

// --- Closed forms and invariances ------------------------------------------------------------------------------

TEST(ReedsShepp, LengthIsAtLeastEuclideanDistanceAndHeadingChange) {
  // Straights do not turn and an arc of length l turns by l/R, so R·|Δθ| (wrapped) bounds the length too.
  const ReedsShepp rs(0.589);
  PoseSource poses(11);
  for (int i = 0; i < 10000; ++i) {
    const Pose a = poses.next(), b = poses.next();
    const double d = rs.distance(a, b);
    EXPECT_GE(d, std::hypot(b.x - a.x, b.y - a.y) - 1e-12);
    EXPECT_GE(d, 0.589 * std::fabs(angle_difference(b.theta, a.theta)) - 1e-12);
  }
}

TEST(ReedsShepp, LengthIsSymmetricUnderSwappingStartAndGoal) {
  // Driving a path backwards from its end retraces it: same length, start and goal exchanged.
  for (const double radius : kRadii) {
    const ReedsShepp rs(radius);
    PoseSource poses(12);
    for (int i = 0; i < 5000; ++i) {
      const Pose a = poses.next(), b = poses.next();
      EXPECT_NEAR(rs.distance(a, b), rs.distance(b, a), 1e-9);
    }
  }
}

TEST(ReedsShepp, LengthIsInvariantUnderTranslatingAndRotatingBothPoses) {
  const ReedsShepp rs(0.589);
  PoseSource poses(13);
  for (int i = 0; i < 5000; ++i) {
    const Pose a = poses.next(), b = poses.next(), motion = poses.next();
    EXPECT_NEAR(rs.distance(to_world(motion, a), to_world(motion, b)), rs.distance(a, b), 1e-9);
  }
}

// Each expected value below is a lower bound that some path attains: the length is at least the Euclidean
// distance, and at least R·|Δθ| (only arcs turn, by 1/R per metre).
TEST(ReedsShepp, CollinearAlignedPosesUseTheStraightDistance) {
  const ReedsShepp rs(0.589);
  for (const double heading : {0.0, 0.7, -2.5, kPi}) {
    const Pose from{1.0, -2.0, heading};
    const Pose ahead{1.0 + 4.0 * std::cos(heading), -2.0 + 4.0 * std::sin(heading), heading};
    const Path path = rs.shortest(from, ahead);
    EXPECT_NEAR(path.length, 4.0, 1e-12);  // Euclidean bound 4, attained by S+ 4
    EXPECT_EQ(path.word(), "S+");
  }
}

TEST(ReedsShepp, PureReverseStraightIsTheDistanceBackwards) {
  const ReedsShepp rs(0.589);
  const Path path = rs.shortest({0, 0, 0}, {-3.0, 0, 0});
  EXPECT_NEAR(path.length, 3.0, 1e-12);  // Euclidean bound 3, attained by S− 3
  EXPECT_EQ(path.word(), "S-");
  EXPECT_NEAR(path.segments[0].length, -3.0, 1e-12);
}

TEST(ReedsShepp, QuarterTurnIsAQuarterCircle) {
  for (const double radius : kRadii) {
    const ReedsShepp rs(radius);
    // (0,0,0) → (R,R,π/2) lies on the left circle: bound R·π/2 from the heading, attained by L+ π/2·R.
    const Path left = rs.shortest({0, 0, 0}, {radius, radius, kPi / 2});
    EXPECT_NEAR(left.length, kPi / 2 * radius, 1e-12);
    EXPECT_EQ(left.word(), "L+");
    EXPECT_EQ(rs.shortest({0, 0, 0}, {radius, -radius, -kPi / 2}).word(), "R+");
    // Reversing along the left circle by a quarter ends at (−R, R, −π/2).
    const Path back = rs.shortest({0, 0, 0}, {-radius, radius, -kPi / 2});
    EXPECT_NEAR(back.length, kPi / 2 * radius, 1e-12);
    EXPECT_EQ(back.word(), "L-");
  }
}

TEST(ReedsShepp, HalfTurnIsAHalfCircle) {
  for (const double radius : kRadii) {
    const ReedsShepp rs(radius);
    // (0,0,0) → (0,2R,π): bound R·π from the heading, attained by the half circle L+ π·R.
    const Path path = rs.shortest({0, 0, 0}, {0, 2 * radius, kPi});
    EXPECT_NEAR(path.length, kPi * radius, 1e-12);
    EXPECT_EQ(path.word(), "L+");
  }
}

TEST(ReedsShepp, InPlaceHeadingChangeCostsTheTurnTimesTheRadius) {
  // Bound R·|Δθ| from the heading. It is attained by C|C|C = L+ a, R− b, L+ a: all three arcs turn
  // counter-clockwise, so the length is exactly the turn. The start's and goal's left circles have centres
  // (0, 1) and (−sin Δθ, cos Δθ) (radius units), 2·sin(Δθ/2) ≤ 2 apart, so a middle circle touching both
  // exists; for Δθ = π the three centres form an equilateral triangle of side 2 and a = b = π/3; for Δθ = π/2
  // the middle arc is b = 2·asin(√2/4) ≈ 0.7227 and a = (π/2 − b)/2 ≈ 0.4240 ≥ 0.
  for (const double radius : kRadii) {
    const ReedsShepp rs(radius);
    const Pose origin{0.5, -1.0, 0.3};
    for (const double turn : {kPi / 2, -kPi / 2, kPi, 1.0, 0.01}) {
      const Pose turned{origin.x, origin.y, origin.theta + turn};
      const Path path = rs.shortest(origin, turned);
      EXPECT_NEAR(path.length, std::fabs(turn) * radius, 1e-12) << "turn " << turn;
      EXPECT_POSE_NEAR(drive_path(origin, path, radius), turned, kPoseTolerance);
    }
    // Other words tie with L+R−L+ here (any whose arcs all turn the same way); check the construction itself.
    const std::vector<Path> candidates = rs.all_candidates({0, 0, 0}, {0, 0, kPi});
    const auto ccc = std::find_if(candidates.begin(), candidates.end(),
                                  [](const Path& c) { return c.word() == "L+R-L+"; });
    ASSERT_NE(ccc, candidates.end());
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(std::fabs(ccc->segments[i].length), kPi / 3 * radius, 1e-12);
  }
}

// --- Degenerate inputs ---------------------------------------------------------------------------------------

TEST(ReedsShepp, IdenticalPosesGiveTheEmptyPath) {
  const ReedsShepp rs(0.589);
  for (const Pose p : {Pose{0, 0, 0}, Pose{3.5, -2.25, kPi}, Pose{-1e6, 4e5, -2.0}, Pose{1e-300, 0, -kPi}}) {
    const Path path = rs.shortest(p, p);
    EXPECT_EQ(path.length, 0.0);
    EXPECT_EQ(path.count, 0);
    EXPECT_EQ(path.word(), "");
    EXPECT_EQ(rs.distance(p, p), 0.0);
    const std::vector<Sample> samples = sample(p, path, 0.589, 0.1);
    ASSERT_EQ(samples.size(), 1u);
    EXPECT_POSE_NEAR(samples.back().pose, p, 0.0);
  }
  // Headings π and −π are the same heading.
  EXPECT_EQ(rs.distance({1, 2, kPi}, {1, 2, -kPi}), 0.0);
}

TEST(ReedsShepp, DegenerateInputsGiveFinitePathsThatReachTheGoal) {
  const Pose o{0, 0, 0};
  const std::vector<Pose> goals = {
      {0, 0, kPi / 2}, {0, 0, kPi}, {0, 0, -kPi}, {0, 0, 1e-9}, {0, 0, -1e-9},         // heading change in place
      {5, 0, kPi}, {-5, 0, kPi}, {0, 5, kPi}, {0, -5, 0}, {0, 0.589 * 2, 0},          // opposite / collinear / lateral
      {1e-9, 0, 0}, {-1e-9, 0, 0}, {0, 1e-9, 0}, {1e-9, 1e-9, 1e-9}, {1e-9, -1e-9, kPi},  // tiny displacements
      {0.589, 0.589, kPi / 2}, {0.589 * 2, 0, 0}, {0, 0.589 * 4, 0}, {0.589 * 2, 0.589 * 2, 0},
      {1e4, -1e4, 1.0}};
  for (const double radius : kRadii) {
    const ReedsShepp rs(radius);
    for (const Pose& g : goals) {
      const Path path = rs.shortest(o, g);
      ASSERT_TRUE(std::isfinite(path.length)) << g.x << " " << g.y << " " << g.theta;
      EXPECT_EQ(rs.distance(o, g), path.length);
      EXPECT_LE(path.count, 5);
      EXPECT_POSE_NEAR(drive_path(o, path, radius), g, kPoseTolerance) << g.x << " " << g.y << " " << g.theta;
      EXPECT_POSE_NEAR(sample(o, path, radius, 0.05).back().pose, g, kPoseTolerance);
      EXPECT_FALSE(rs.all_candidates(o, g).empty());
      for (const Path& c : rs.all_candidates(o, g)) EXPECT_GE(c.length, path.length - 1e-12);
    }
  }
}

TEST(ReedsShepp, TinyDisplacementsGiveTinyOrSquareRootLengths) {
  // Along the heading a 1e-9 m move costs 1e-9 m; sideways it needs a parking manoeuvre, whose length shrinks
  // like the square root of the offset; both must stay small and finite.
  const ReedsShepp rs(0.589);
  EXPECT_NEAR(rs.distance({0, 0, 0}, {1e-9, 0, 0}), 1e-9, 1e-15);
  EXPECT_NEAR(rs.distance({0, 0, 0}, {-1e-9, 0, 0}), 1e-9, 1e-15);
  const double sideways = rs.distance({0, 0, 0}, {0, 1e-9, 0});
  EXPECT_GT(sideways, 1e-9);
  EXPECT_LT(sideways, 1e-3);
}

// --- Optimality ----------------------------------------------------------------------------------------------

TEST(ReedsShepp, NoCandidateWordIsShorterThanTheShortest) {
  struct Setting {
    double radius, half_width;
  };
  // Near each other (every family feasible somewhere) and spread over the benchmark's 20 m square.
  for (const Setting setting : {Setting{0.589, 4 * 0.589}, Setting{0.589, 10.0}, Setting{3.0, 12.0}}) {
    const double radius = setting.radius;
    const ReedsShepp rs(radius);
    PoseSource poses(21, setting.half_width);
    for (int i = 0; i < 2000; ++i) {
      const Pose from = poses.next(), to = poses.next();
      const Path best = rs.shortest(from, to);
      const std::vector<Path> candidates = rs.all_candidates(from, to);
      ASSERT_FALSE(candidates.empty());
      std::set<std::string> seen;
      bool best_word_among_candidates = false;
      for (const Path& c : candidates) {
        const std::string word = c.word();
        EXPECT_EQ(all_48_words().count(word), 1u) << word;
        EXPECT_TRUE(seen.insert(word).second) << "word listed twice: " << word;
        EXPECT_POSE_NEAR(drive_path(from, c, radius), to, kPoseTolerance) << word;
        EXPECT_GE(c.length, best.length - 1e-12) << word << " beats " << best.word();
        double sum = 0.0;
        for (int k = 0; k < c.count; ++k) sum += std::fabs(c.segments[k].length);
        EXPECT_NEAR(c.length, sum, 1e-12);
        best_word_among_candidates |= std::fabs(c.length - best.length) <= 1e-9;
      }
      EXPECT_TRUE(best_word_among_candidates) << "the optimum is not one of the 48 words' paths";
    }
  }
}

TEST(ReedsShepp, EveryOneOfTheFortyEightWordsIsFeasibleForSomeGoal) {
  const ReedsShepp rs(1.0);
  PoseSource poses(22, 3.0);
  std::set<std::string> seen;
  for (int i = 0; i < 20000 && seen.size() < 48; ++i)
    for (const Path& c : rs.all_candidates(poses.next(), poses.next())) seen.insert(c.word());
  EXPECT_EQ(seen, all_48_words());
  EXPECT_EQ(static_cast<int>(seen.size()), kWordCount);
}

TEST(ReedsShepp, DistanceEqualsShortestLengthBitForBit) {
  const ReedsShepp rs(0.589);
  PoseSource poses(23);
  for (int i = 0; i < 10000; ++i) {
    const Pose a = poses.next(), b = poses.next();
    EXPECT_EQ(rs.distance(a, b), rs.shortest(a, b).length);
  }
}

/// A path given as (curvature, signed length) pieces, the brute-force searches' currency.
struct Piece {
  double kappa, length;
};

Pose drive_pieces(Pose p, const std::vector<Piece>& pieces) {
  for (const Piece& piece : pieces) p = drive(p, piece.kappa, piece.length);
  return p;
}

double total(const std::vector<Piece>& pieces) {
  double sum = 0.0;
  for (const Piece& piece : pieces) sum += std::fabs(piece.length);
  return sum;
}

// Any path the search builds reaches its own end pose, so its length bounds the optimum there from above: the
// solver must never be longer. This needs no formula of the solver, only the test's own integration.
TEST(ReedsShepp, DenseGridOfThreeSegmentPathsNeverBeatsTheSolver) {
  const double radius = 0.589;
  const ReedsShepp rs(radius);
  const Pose start{1.3, -0.7, 0.4};
  std::vector<double> arc_lengths, straight_lengths;
  for (int k = -12; k <= 12; ++k) arc_lengths.push_back(k * kPi / 12 * radius);  // every 15°, ±half turn
  for (int k = -12; k <= 12; ++k) straight_lengths.push_back(k * 0.25 * radius);  // ±3R
  const double kappas[] = {1.0 / radius, 0.0, -1.0 / radius};
  int checked = 0, beaten = 0;
  double worst = 0.0;
  for (const double k1 : kappas)
    for (const double k2 : kappas)
      for (const double k3 : kappas) {
        const auto& g1 = k1 == 0.0 ? straight_lengths : arc_lengths;
        const auto& g2 = k2 == 0.0 ? straight_lengths : arc_lengths;
        const auto& g3 = k3 == 0.0 ? straight_lengths : arc_lengths;
        for (const double l1 : g1)
          for (const double l2 : g2)
            for (const double l3 : g3) {
              const std::vector<Piece> pieces{{k1, l1}, {k2, l2}, {k3, l3}};
              const double excess = rs.distance(start, drive_pieces(start, pieces)) - total(pieces);
              ++checked;
              if (excess > 1e-9) ++beaten;
              worst = std::max(worst, excess);
            }
      }
  EXPECT_EQ(checked, 27 * 25 * 25 * 25);
  EXPECT_EQ(beaten, 0) << "worst excess " << worst << " m";
}

TEST(ReedsShepp, RandomPathsOfUpToFiveSegmentsNeverBeatTheSolver) {
  // Lengths favour the special values of the CCCC/CCSC/CCSCC words: exact quarter turns, zero, equal arcs.
  for (const double radius : {0.45, 1.0}) {
    const ReedsShepp rs(radius);
    std::mt19937_64 rng(31);
    std::uniform_int_distribution<int> count(1, 5), steer(0, 2), special(0, 5);
    std::uniform_real_distribution<double> arc(-kPi, kPi), straight(-4.0, 4.0), unit(0.0, 1.0);
    int beaten = 0;
    double worst = 0.0;
    for (int i = 0; i < 100000; ++i) {
      std::vector<Piece> pieces;
      const int n = count(rng);
      for (int k = 0; k < n; ++k) {
        const int s = steer(rng);
        const double kappa = s == 0 ? 1.0 / radius : s == 1 ? 0.0 : -1.0 / radius;
        double l = (kappa == 0.0 ? straight(rng) : arc(rng)) * radius;
        switch (special(rng)) {
          case 0: l = 0.0; break;
          case 1: if (kappa != 0.0) l = (unit(rng) < 0.5 ? -1 : 1) * kPi / 2 * radius; break;
          case 2: if (k > 0 && kappa != 0.0) l = (unit(rng) < 0.5 ? -1 : 1) * pieces.back().length; break;
          default: break;
        }
        pieces.push_back({kappa, l});
      }
      const Pose start{0.2, 0.1, -1.0};
      const double excess = rs.distance(start, drive_pieces(start, pieces)) - total(pieces);
      if (excess > 1e-9) ++beaten;
      worst = std::max(worst, excess);
    }
    EXPECT_EQ(beaten, 0) << "radius " << radius << ": worst excess " << worst << " m";
  }
}

/// A path of `word` ("L+R-S-L-") with random lengths of the sizes optimal paths have: arcs up to a quarter
/// turn and straights up to 4R, except that in the CCSC/CCSCC words an arc between the straight and a cusp is
/// an exact quarter turn, and the two middle arcs of the CCCC words are equal.
std::vector<Piece> random_path_of_word(const std::string& word, double radius, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> arc(0.0, kPi / 2), straight(0.0, 4.0);
  const int n = static_cast<int>(word.size() / 2);
  const std::size_t s_at = word.find('S');
  const int straight_index = s_at == std::string::npos ? -1 : static_cast<int>(s_at / 2);
  const bool cccc = n == 4 && straight_index < 0;
  const double equal_arc = arc(rng);
  std::vector<Piece> pieces;
  for (int k = 0; k < n; ++k) {
    const char letter = word[2 * k];
    const double sign = word[2 * k + 1] == '+' ? 1.0 : -1.0;
    // The quarter turns sit next to the straight, never at either end of the path.
    const bool quarter_turn = straight_index >= 0 && std::abs(k - straight_index) == 1 && k > 0 && k < n - 1;
    double l = arc(rng);
    if (letter == 'S') l = straight(rng);
    else if (quarter_turn) l = kPi / 2;
    else if (cccc && (k == 1 || k == 2)) l = equal_arc;
    const double kappa = letter == 'L' ? 1.0 / radius : letter == 'R' ? -1.0 / radius : 0.0;
    pieces.push_back({kappa, sign * l * radius});
  }
  return pieces;
}

TEST(ReedsShepp, PathsOfEveryWordNeverBeatTheSolverAndEachWordIsSometimesOptimal) {
  const double radius = 0.589;
  const ReedsShepp rs(radius);
  std::mt19937_64 rng(61);
  const Pose start{-0.4, 2.0, 2.2};
  for (const std::string& word : all_48_words()) {
    int beaten = 0, optimal = 0;
    double worst = 0.0;
    for (int i = 0; i < 5000; ++i) {
      const std::vector<Piece> pieces = random_path_of_word(word, radius, rng);
      const double excess = rs.distance(start, drive_pieces(start, pieces)) - total(pieces);
      if (excess > 1e-9) ++beaten;
      if (excess > -1e-9) ++optimal;
      worst = std::max(worst, excess);
    }
    EXPECT_EQ(beaten, 0) << word << ": worst excess " << worst << " m";
    // Each word is the optimum for some of these goals (within 1e-9), so none of the 48 formulas is idle.
    EXPECT_GE(optimal, 100) << word;
  }
}

/// The planner-like price of a list of pieces, computed here from the pieces alone: per metre by kind and direction,
/// per junction by |Δsteer| (left +1, straight 0, right −1) and by a change of direction.
struct TestPrice {
  double straight_forward, straight_reverse, arc_forward, arc_reverse, steer_change, direction_change;
  double operator()(const std::vector<Piece>& pieces) const {
    double cost = 0.0;
    bool first = true;
    double steer_before = 0.0;
    bool reverse_before = false;
    for (const Piece& p : pieces) {
      if (std::fabs(p.length) < 1e-12) continue;
      const bool reverse = p.length < 0, arc = p.kappa != 0.0;
      const double steer = p.kappa > 0 ? 1.0 : p.kappa < 0 ? -1.0 : 0.0;
      cost += std::fabs(p.length) * (arc ? (reverse ? arc_reverse : arc_forward) : (reverse ? straight_reverse : straight_forward));
      if (!first) cost += steer_change * std::fabs(steer - steer_before) + (reverse != reverse_before ? direction_change : 0.0);
      first = false;
      steer_before = steer;
      reverse_before = reverse;
    }
    return cost;
  }
  Pricing pricing() const {
    Pricing p;
    p.straight_forward = straight_forward;
    p.straight_reverse = straight_reverse;
    p.arc_forward = arc_forward;
    p.arc_reverse = arc_reverse;
    p.steer_change = steer_change;
    p.direction_change = direction_change;
    return p;
  }
};

/// The planner's prices with Table I/II (Ackermann: R = 0.589 m, C_reverse 2, C_steer 1 per 0.2 m step at 30°).
const TestPrice kAckermannPrice{1.0, 11.0, 1.0 + 0.5236 / 0.2, 11.0 + 0.5236 / 0.2, 0.5236, 1.0};

std::vector<Piece> pieces_of(const Path& path, double radius) {
  std::vector<Piece> pieces;
  for (int i = 0; i < path.count; ++i) pieces.push_back({kappa_of(path.segments[i].steer, radius), path.segments[i].length});
  return pieces;
}

TEST(ReedsSheppCheapest, UnderLengthPricingItIsTheShortestPath) {
  for (const double radius : kRadii) {
    const ReedsShepp rs(radius);
    PoseSource source(81);
    const TestPrice length_only{1, 1, 1, 1, 0, 0};
    for (int i = 0; i < 2000; ++i) {
      const Pose a = source.next(), b = source.next();
      EXPECT_NEAR(rs.cheapest_cost(a, b, length_only.pricing()), rs.distance(a, b), 1e-9 * (1 + rs.distance(a, b)));
    }
  }
}

TEST(ReedsSheppCheapest, PathsReachTheGoalCostWhatTheyArePricedAndComeCheapestFirst) {
  const double radius = 0.589;
  const ReedsShepp rs(radius);
  PoseSource source(82);
  for (int i = 0; i < 2000; ++i) {
    const Pose a = source.next(), b = source.next();
    std::array<PricedPath, kMaxCheapest> out;
    const int n = rs.cheapest(a, b, kAckermannPrice.pricing(), out.data(), kMaxCheapest);
    ASSERT_GE(n, 1);
    EXPECT_NEAR(out[0].cost, rs.cheapest_cost(a, b, kAckermannPrice.pricing()), 1e-9 * (1 + out[0].cost));
    for (int k = 0; k < n; ++k) {
      EXPECT_POSE_NEAR(drive_path(a, out[k].path, radius), b, kPoseTolerance);
      EXPECT_NEAR(kAckermannPrice(pieces_of(out[k].path, radius)), out[k].cost, 1e-9 * (1 + out[k].cost));
      if (k > 0) {
        EXPECT_LE(out[k - 1].cost, out[k].cost);
        EXPECT_NE(out[k - 1].path.word() + std::to_string(out[k - 1].path.length),
                  out[k].path.word() + std::to_string(out[k].path.length));
      }
    }
  }
}

TEST(ReedsSheppCheapest, NoPathOfAnyWordIsCheaperAndTheCheapestIsOftenNotTheShortest) {
  const double radius = 0.589;
  const ReedsShepp rs(radius);
  std::mt19937_64 rng(83);
  const Pose start{0.3, -1.1, 0.7};
  int beaten = 0, differs = 0, checked = 0;
  double worst = 0.0;
  for (const std::string& word : all_48_words()) {
    for (int i = 0; i < 500; ++i) {
      const std::vector<Piece> pieces = random_path_of_word(word, radius, rng);
      const Pose goal = drive_pieces(start, pieces);
      const double excess = rs.cheapest_cost(start, goal, kAckermannPrice.pricing()) - kAckermannPrice(pieces);
      ++checked;
      if (excess > 1e-9) ++beaten;
      worst = std::max(worst, excess);
      PricedPath cheapest;
      rs.cheapest(start, goal, kAckermannPrice.pricing(), &cheapest, 1);
      if (cheapest.path.length > rs.distance(start, goal) + 1e-6) ++differs;
    }
  }
  EXPECT_EQ(beaten, 0) << "worst excess " << worst;
  // Reversing costs 11 per metre here: the cheapest path is frequently a longer one that drives forward.
  EXPECT_GT(differs, checked / 10);
}

TEST(ReedsSheppCheapest, TheArrivingMotionIsPricedAtTheFirstJunction) {
  const double radius = 0.589;
  const ReedsShepp rs(radius);
  const Pose a{0, 0, 0}, b{3, 0, 0};  // straight ahead: the cheapest path is the 3 m line
  Pricing p = kAckermannPrice.pricing();
  EXPECT_NEAR(rs.cheapest_cost(a, b, p), 3.0, 1e-12);
  p.has_previous = true;
  p.previous_steer = 1.0;  // arriving at full left lock: straightening costs one unit of steer change
  p.previous_direction = 1;
  EXPECT_NEAR(rs.cheapest_cost(a, b, p), 3.0 + p.steer_change, 1e-12);
  p.previous_direction = -1;  // arriving in reverse: plus a cusp
  EXPECT_NEAR(rs.cheapest_cost(a, b, p), 3.0 + p.steer_change + p.direction_change, 1e-12);
}

/// Newton's method on the three signed lengths of a three-segment word so that it ends at `goal` from the
/// origin; the Jacobian is exact: lengthening piece i moves the end like a rigid motion about the end of piece
/// i (its tangent, plus a rotation at rate κ_i). Returns false if it does not converge.
bool solve_three_pieces(std::array<Piece, 3>& p, const Pose& goal) {
  for (int iteration = 0; iteration < 40; ++iteration) {
    Pose ends[3];
    Pose pose{0, 0, 0};
    for (int i = 0; i < 3; ++i) ends[i] = pose = drive(pose, p[i].kappa, p[i].length);
    const double r[3] = {pose.x - goal.x, pose.y - goal.y, angle_difference(pose.theta, goal.theta)};
    if (std::fabs(r[0]) + std::fabs(r[1]) + std::fabs(r[2]) < 1e-13) return true;
    double j[3][3];  // rows x, y, θ; column i = ∂/∂length_i
    for (int i = 0; i < 3; ++i) {
      j[0][i] = std::cos(ends[i].theta) - p[i].kappa * (pose.y - ends[i].y);
      j[1][i] = std::sin(ends[i].theta) + p[i].kappa * (pose.x - ends[i].x);
      j[2][i] = p[i].kappa;
    }
    const double det = j[0][0] * (j[1][1] * j[2][2] - j[1][2] * j[2][1]) -
                       j[0][1] * (j[1][0] * j[2][2] - j[1][2] * j[2][0]) +
                       j[0][2] * (j[1][0] * j[2][1] - j[1][1] * j[2][0]);
    if (std::fabs(det) < 1e-12) return false;
    for (int i = 0; i < 3; ++i) {  // Cramer's rule for J·δ = −r
      double m[3][3];
      for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) m[row][col] = col == i ? -r[row] : j[row][col];
      const double d = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                       m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
      const double step = d / det;
      p[i].length += std::clamp(step, -0.5, 0.5);  // damped: keeps Newton within one solution's basin
    }
  }
  return false;
}

TEST(ReedsShepp, GridSearchWithNewtonRefinementNeverBeatsTheSolver) {
  // For goals near the start, every three-segment word (no letter twice in a row) is started from a grid over
  // its first two lengths and refined by Newton until it ends exactly at the goal; the shortest converged
  // path must not beat the solver.
  const ReedsShepp rs(1.0);
  PoseSource poses(41, 2.5);
  const double kappas[] = {1.0, 0.0, -1.0};
  int solved_goals = 0;
  for (int goal_index = 0; goal_index < 60; ++goal_index) {
    const Pose goal = poses.next();
    double brute = std::numeric_limits<double>::infinity();
    for (const double k1 : kappas)
      for (const double k2 : kappas)
        for (const double k3 : kappas) {
          if (k1 == k2 || k2 == k3) continue;
          for (int a = -6; a <= 6; ++a)
            for (int b = -6; b <= 6; ++b) {
              std::array<Piece, 3> p{{{k1, a * (k1 == 0.0 ? 0.6 : kPi / 6)},
                                      {k2, b * (k2 == 0.0 ? 0.6 : kPi / 6)},
                                      {k3, 0.0}}};
              if (solve_three_pieces(p, goal))
                brute = std::min(brute, std::fabs(p[0].length) + std::fabs(p[1].length) + std::fabs(p[2].length));
            }
        }
    if (!std::isfinite(brute)) continue;
    ++solved_goals;
    EXPECT_LE(rs.distance({0, 0, 0}, goal), brute + 1e-9) << goal.x << " " << goal.y << " " << goal.theta;
  }
  EXPECT_GE(solved_goals, 50);  // the search itself must work for it to prove anything
}

// --- Sampling ------------------------------------------------------------------------------------------------

TEST(ReedsShepp, EverySampleFollowsTheDeclaredCurvatureAndDirection) {
  for (const double radius : kRadii) {
    const ReedsShepp rs(radius);
    PoseSource poses(51, 3.0);
    for (int i = 0; i < 2000; ++i) {
      const Pose from = poses.next(), to = poses.next();
      const Path path = rs.shortest(from, to);
      const double step = 0.3;
      const std::vector<Sample> samples = sample(from, path, radius, step);
      for (std::size_t k = 0; k + 1 < samples.size(); ++k) {
        const Sample& a = samples[k];
        const Sample& b = samples[k + 1];
        ASSERT_TRUE(a.direction == 1 || a.direction == -1);
        const bool declared = a.curvature == 0.0 || std::fabs(std::fabs(a.curvature) - 1.0 / radius) < 1e-15;
        EXPECT_TRUE(declared) << a.curvature;
        const double ds = b.s - a.s;
        EXPECT_GT(ds, 0.0);
        EXPECT_LE(ds, step + 1e-12);
        EXPECT_POSE_NEAR(drive(a.pose, a.curvature, a.direction * ds), b.pose, 1e-9);
      }
    }
  }
}

TEST(ReedsShepp, SamplesIncludeEverySegmentBoundaryAndTheGrid) {
  const double radius = 0.589;
  const ReedsShepp rs(radius);
  PoseSource poses(52, 3.0);
  for (int i = 0; i < 500; ++i) {
    const Pose from = poses.next(), to = poses.next();
    const Path path = rs.shortest(from, to);
    const double step = 0.2;
    const std::vector<Sample> samples = sample(from, path, radius, step);
    double boundary = 0.0;
    Pose boundary_pose = from;
    for (int k = 0; k < path.count; ++k) {
      boundary += std::fabs(path.segments[k].length);
      boundary_pose = drive(boundary_pose, kappa_of(path.segments[k].steer, radius), path.segments[k].length);
      const auto at = std::find_if(samples.begin(), samples.end(),
                                   [&](const Sample& s) { return std::fabs(s.s - boundary) < 1e-12; });
      ASSERT_NE(at, samples.end()) << "no sample at the end of segment " << k;
      EXPECT_POSE_NEAR(at->pose, boundary_pose, 1e-9);
      // The boundary sample carries the motion leaving it (the next segment), the last one the motion arriving.
      const Segment& described = k + 1 < path.count ? path.segments[k + 1] : path.segments[k];
      EXPECT_EQ(at->direction, described.length < 0 ? -1 : 1);
      EXPECT_EQ(at->curvature, kappa_of(described.steer, radius));
    }
    for (double s = step; s < path.length - 1e-9; s += step) {
      const bool found = std::any_of(samples.begin(), samples.end(),
                                     [&](const Sample& x) { return std::fabs(x.s - s) < 1e-9; });
      EXPECT_TRUE(found) << "grid point " << s;
    }
  }
}

TEST(ReedsShepp, InterpolateAgreesWithTheSamplesAndClampsAtTheEnds) {
  const double radius = 1.0;
  const ReedsShepp rs(radius);
  PoseSource poses(53, 4.0);
  for (int i = 0; i < 500; ++i) {
    const Pose from = poses.next(), to = poses.next();
    const Path path = rs.shortest(from, to);
    for (const Sample& s : sample(from, path, radius, 0.37))
      EXPECT_POSE_NEAR(interpolate(from, path, radius, s.s), s.pose, 1e-12);
    EXPECT_POSE_NEAR(interpolate(from, path, radius, -1.0), from, 0.0);
    EXPECT_POSE_NEAR(interpolate(from, path, radius, path.length + 5.0), to, kPoseTolerance);
  }
}

TEST(ReedsShepp, SampleWithoutAPositiveStepGivesTheBoundariesOnly) {
  Path path;  // L+ 1, S− 2, R+ 0.5
  path.segments = {{{Steer::left, 1.0}, {Steer::straight, -2.0}, {Steer::right, 0.5}}};
  path.count = 3;
  path.length = 3.5;
  for (const double step : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()})
    EXPECT_EQ(sample({0, 0, 0}, path, 1.0, step).size(), 4u);
}

// --- Value types and preconditions -----------------------------------------------------------------------------

TEST(ReedsShepp, WordGivesLetterAndDirectionPerSegment) {
  Path path;
  path.segments = {{{Steer::left, 1.0}, {Steer::straight, 2.0}, {Steer::right, -0.5}}};
  path.count = 3;
  EXPECT_EQ(path.word(), "L+S+R-");
  EXPECT_EQ(Path{}.word(), "");
}

TEST(ReedsShepp, ConstructorRejectsRadiiThatAreNotPositiveAndFinite) {
  EXPECT_THROW(ReedsShepp(0.0), std::invalid_argument);
  EXPECT_THROW(ReedsShepp(-1.0), std::invalid_argument);
  EXPECT_THROW(ReedsShepp{std::numeric_limits<double>::quiet_NaN()}, std::invalid_argument);
  EXPECT_THROW(ReedsShepp{std::numeric_limits<double>::infinity()}, std::invalid_argument);
  EXPECT_EQ(ReedsShepp(0.589).radius(), 0.589);
}

}  // namespace
}  // namespace quadsteer::rs
