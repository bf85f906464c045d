// FootprintChecker and the exact shape predicates: the checker never accepts a footprint that meets an
// occupied cell or leaves the map, agrees with an independent brute force, and handles the edge cases
// named in docs/collision.md.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "quadsteer/world/collision.hpp"
#include "quadsteer/world/grid_map.hpp"
#include "quadsteer/world/obstacle.hpp"

namespace quadsteer {
namespace {

// ---- Independent brute force (shares no code with the checker) ------------------------------------------

struct Corners {
  std::array<Vec2, 4> p;
};

Corners rectangle_corners(const Pose& pose, double length, double width) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const double hl = 0.5 * length, hw = 0.5 * width;
  Corners out;
  const double sx[4] = {1, 1, -1, -1}, sy[4] = {-1, 1, 1, -1};
  for (int i = 0; i < 4; ++i) {
    out.p[i] = {pose.x + sx[i] * hl * c - sy[i] * hw * s, pose.y + sx[i] * hl * s + sy[i] * hw * c};
  }
  return out;
}

/// Closed SAT between the rectangle and a closed axis-aligned square.
bool rectangle_meets_box(const Corners& r, double theta, double bx0, double by0, double bx1, double by1) {
  const std::array<Vec2, 4> box{Vec2{bx0, by0}, Vec2{bx1, by0}, Vec2{bx1, by1}, Vec2{bx0, by1}};
  const std::array<Vec2, 4> axes{Vec2{1, 0}, Vec2{0, 1}, Vec2{std::cos(theta), std::sin(theta)},
                                 Vec2{-std::sin(theta), std::cos(theta)}};
  for (const Vec2& axis : axes) {
    double a_lo = 1e300, a_hi = -1e300, b_lo = 1e300, b_hi = -1e300;
    for (const Vec2& p : r.p) {
      a_lo = std::min(a_lo, p.dot(axis));
      a_hi = std::max(a_hi, p.dot(axis));
    }
    for (const Vec2& p : box) {
      b_lo = std::min(b_lo, p.dot(axis));
      b_hi = std::max(b_hi, p.dot(axis));
    }
    if (a_hi < b_lo || b_hi < a_lo) return false;
  }
  return true;
}

/// Free by brute force: strictly inside the map rectangle, and no occupied cell square met (the cells
/// outside the rectangle's bounding box cannot meet it: the x or y axis separates them).
bool brute_force_free(const GridMap& map, const Pose& pose, double length, double width) {
  const Corners r = rectangle_corners(pose, length, width);
  double x_lo = 1e300, x_hi = -1e300, y_lo = 1e300, y_hi = -1e300;
  for (const Vec2& p : r.p) {
    x_lo = std::min(x_lo, p.x());
    x_hi = std::max(x_hi, p.x());
    y_lo = std::min(y_lo, p.y());
    y_hi = std::max(y_hi, p.y());
  }
  const Vec2 o = map.origin();
  if (!(x_lo > o.x() && x_hi < o.x() + map.width() && y_lo > o.y() && y_hi < o.y() + map.height()))
    return false;
  const double res = map.resolution();
  const int c0 = static_cast<int>(std::floor((x_lo - o.x()) / res)) - 1;
  const int c1 = static_cast<int>(std::floor((x_hi - o.x()) / res)) + 1;
  const int r0 = static_cast<int>(std::floor((y_lo - o.y()) / res)) - 1;
  const int r1 = static_cast<int>(std::floor((y_hi - o.y()) / res)) + 1;
  for (int c = c0; c <= c1; ++c) {
    for (int row = r0; row <= r1; ++row) {
      if (!map.occupied(c, row)) continue;
      const double bx0 = o.x() + c * res, by0 = o.y() + row * res;
      if (rectangle_meets_box(r, pose.theta, bx0, by0, o.x() + (c + 1) * res, o.y() + (row + 1) * res))
        return false;
    }
  }
  return true;
}

// ---- Fixtures -----------------------------------------------------------------------------------------

constexpr double kLength = 1.0;
constexpr double kWidth = 0.62;

/// 12.03 m × 9.01 m at 0.05 m (so the last column and row reach past the map rectangle) with random
/// rectangles, circles and non-convex (star-shaped) polygons, some reaching past the map edge.
MapSpec random_world(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(-0.5, 12.5), uy(-0.5, 9.5), size(0.05, 1.5), angle(0, kTwoPi);
  MapSpec spec;
  spec.width = 12.03;
  spec.height = 9.01;
  spec.resolution = 0.05;
  for (int i = 0; i < 12; ++i) spec.obstacles.push_back(RectObstacle{ux(rng), uy(rng), size(rng), size(rng)});
  for (int i = 0; i < 8; ++i) spec.obstacles.push_back(CircleObstacle{ux(rng), uy(rng), 0.5 * size(rng)});
  for (int i = 0; i < 8; ++i) {
    const Vec2 c{ux(rng), uy(rng)};
    const int n = 5 + static_cast<int>(rng() % 6);
    PolygonObstacle star;
    const double phase = angle(rng);
    for (int k = 0; k < n; ++k) {
      const double a = phase + kTwoPi * k / n;
      const double r = (k % 2 == 0 ? 1.0 : 0.35) * size(rng);
      star.points.push_back(c + r * Vec2{std::cos(a), std::sin(a)});
    }
    spec.obstacles.push_back(star);
  }
  return spec;
}

/// A 10 m × 10 m empty map at 0.25 m (a power of two: every cell boundary is exact in binary).
MapSpec empty_world() {
  MapSpec spec;
  spec.width = 10.0;
  spec.height = 10.0;
  spec.resolution = 0.25;
  return spec;
}

/// empty_world with the given cells occupied through the raster.
MapSpec raster_world(const std::vector<CellIndex>& occupied) {
  MapSpec spec = empty_world();
  spec.raster_cols = 40;
  spec.raster_rows = 40;
  spec.raster.assign(40 * 40, 0);
  for (const CellIndex& c : occupied) spec.raster[c.row * 40 + c.col] = 1;
  return spec;
}

// ---- Shape predicates -----------------------------------------------------------------------------------

TEST(OrientedRect, CornersAreCounterClockwiseFromFrontRight) {
  const OrientedRect r{Vec2{1.0, 2.0}, kPi / 2, 0.5, 0.25};
  const auto c = r.corners();
  EXPECT_NEAR(c[0].x(), 1.25, 1e-12);  // front-right: ahead (+y) and to the right (+x)
  EXPECT_NEAR(c[0].y(), 2.5, 1e-12);
  EXPECT_NEAR(c[1].x(), 0.75, 1e-12);
  EXPECT_NEAR(c[1].y(), 2.5, 1e-12);
  EXPECT_NEAR(c[2].x(), 0.75, 1e-12);
  EXPECT_NEAR(c[2].y(), 1.5, 1e-12);
  EXPECT_NEAR(c[3].x(), 1.25, 1e-12);
  EXPECT_NEAR(c[3].y(), 1.5, 1e-12);
}

TEST(Intersects, TouchingShapesIntersectBecauseAllSetsAreClosed) {
  const OrientedRect r{Vec2{0.0, 0.0}, 0.0, 1.0, 0.5};  // [-1, 1] × [-0.5, 0.5]
  EXPECT_TRUE(intersects(r, Obstacle{RectObstacle{1.0, -2.0, 1.0, 4.0}}));
  EXPECT_FALSE(intersects(r, Obstacle{RectObstacle{1.0 + 1e-9, -2.0, 1.0, 4.0}}));
  EXPECT_TRUE(intersects(r, Obstacle{CircleObstacle{0.0, 1.0, 0.5}}));
  EXPECT_FALSE(intersects(r, Obstacle{CircleObstacle{0.0, 1.0 + 1e-9, 0.5}}));
  EXPECT_TRUE(intersects(r, Obstacle{PolygonObstacle{{Vec2{1, 0}, Vec2{2, -1}, Vec2{2, 1}}}}));
  EXPECT_TRUE(intersects(r, AlignedBox{-3.0, 0.5, -1.0, 1.0}));  // corner to corner
}

TEST(Intersects, RotatedRectangleMissesCornerInsideItsBoundingBox) {
  // A 45° square of half size 1 about the origin is the diamond |x| + |y| ≤ √2; the box's corner (0.8, 0.8)
  // is inside the diamond's bounding box but |x| + |y| = 1.6 > √2.
  const OrientedRect diamond{Vec2{0.0, 0.0}, kPi / 4, 1.0, 1.0};
  const Obstacle box{RectObstacle{0.8, 0.8, 1.0, 1.0}};
  EXPECT_FALSE(intersects(diamond, box));
  EXPECT_TRUE(intersects(diamond, Obstacle{RectObstacle{0.7, 0.7, 1.0, 1.0}}));
  EXPECT_FALSE(intersects(diamond, Obstacle{CircleObstacle{1.0, 1.0, 0.4}}));  // distance to edge 0.586
  EXPECT_TRUE(intersects(diamond, Obstacle{CircleObstacle{1.0, 1.0, 0.6}}));
}

TEST(Intersects, RectangleInConcaveNotchIsClearAndRectangleInsidePolygonHits) {
  // A U: outer [0, 6] × [0, 4], notch [2, 4] × [1, 4] open at the top.
  const Obstacle u{PolygonObstacle{
      {Vec2{0, 0}, Vec2{6, 0}, Vec2{6, 4}, Vec2{4, 4}, Vec2{4, 1}, Vec2{2, 1}, Vec2{2, 4}, Vec2{0, 4}}}};
  EXPECT_FALSE(intersects(OrientedRect{Vec2{3.0, 2.5}, 0.3, 0.6, 0.4}, u));  // in the notch
  EXPECT_TRUE(intersects(OrientedRect{Vec2{1.0, 2.0}, 0.3, 0.5, 0.3}, u));   // wholly inside the left arm
  EXPECT_TRUE(intersects(OrientedRect{Vec2{3.0, 2.0}, 0.0, 5.0, 5.0}, u));   // polygon wholly inside
  EXPECT_TRUE(intersects(OrientedRect{Vec2{3.0, 1.5}, 0.0, 0.5, 0.5}, u));   // touches the notch floor
  EXPECT_TRUE(contains(u, Vec2{1.0, 3.0}));
  EXPECT_FALSE(contains(u, Vec2{3.0, 3.0}));
  EXPECT_TRUE(contains(u, Vec2{3.0, 1.0}));  // on the boundary
}

TEST(Intersects, RectObstacleAgreesWithTheSameRectangleAsPolygon) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3, 3), a(-kPi, kPi), s(0.1, 2);
  int disagreements = 0;
  for (int i = 0; i < 20000; ++i) {
    const RectObstacle rect{u(rng), u(rng), s(rng), s(rng)};
    const PolygonObstacle poly{{Vec2{rect.x, rect.y}, Vec2{rect.x + rect.w, rect.y},
                                Vec2{rect.x + rect.w, rect.y + rect.h}, Vec2{rect.x, rect.y + rect.h}}};
    const OrientedRect r{Vec2{u(rng), u(rng)}, a(rng), s(rng), s(rng)};
    if (intersects(r, Obstacle{rect}) != intersects(r, Obstacle{poly})) ++disagreements;
  }
  EXPECT_EQ(disagreements, 0);
}

// ---- FootprintChecker: random poses against brute force --------------------------------------------------

TEST(FootprintChecker, NeverAcceptsWhatBruteForceRejectsOnRandomWorld) {
  const GridMap map = GridMap::build(random_world(2024));
  const FootprintChecker checker(map, kLength, kWidth);
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> ux(-0.3, 12.3), uy(-0.3, 9.3), a(-kPi, kPi);
  int unsafe = 0, overcautious = 0, free_count = 0;
  const double axis_headings[] = {0.0, kPi / 2, kPi, -kPi / 2};
  for (int i = 0; i < 100000; ++i) {
    // One pose in eight on an exact axis heading, where the rectangle's edges are axis-parallel.
    const double theta = i % 8 == 0 ? axis_headings[(i / 8) % 4] : a(rng);
    const Pose pose{ux(rng), uy(rng), theta};
    const bool fast = checker.is_free(pose);
    const bool brute = brute_force_free(map, pose, kLength, kWidth);
    unsafe += fast && !brute;
    overcautious += !fast && brute;
    free_count += fast;
  }
  EXPECT_EQ(unsafe, 0);
  // The checker is only conservative within the 1 nm contact margin, which random poses never hit.
  EXPECT_EQ(overcautious, 0);
  EXPECT_GT(free_count, 10000);  // the sample exercises both answers
  EXPECT_LT(free_count, 90000);
}

TEST(FootprintChecker, NeverAcceptsFootprintMeetingExactObstacle) {
  const MapSpec spec = random_world(5);
  const GridMap map = GridMap::build(spec);
  const FootprintChecker checker(map, kLength, kWidth);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(0.0, 12.0), uy(0.0, 9.0), a(-kPi, kPi);
  int unsafe = 0, accepted = 0;
  for (int i = 0; i < 30000; ++i) {
    const Pose pose{ux(rng), uy(rng), a(rng)};
    if (!checker.is_free(pose)) continue;
    ++accepted;
    for (const Obstacle& o : spec.obstacles) unsafe += intersects(checker.footprint(pose), o);
  }
  EXPECT_EQ(unsafe, 0);
  EXPECT_GT(accepted, 1000);
}

TEST(FootprintChecker, HeadingAndHeadingPlusPiGiveTheSameAnswer) {
  const GridMap map = GridMap::build(random_world(11));
  const FootprintChecker checker(map, kLength, kWidth);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> ux(0.0, 12.0), uy(0.0, 9.0), a(-kPi, kPi);
  int differ = 0;
  for (int i = 0; i < 20000; ++i) {
    const Pose p{ux(rng), uy(rng), a(rng)};
    differ += checker.is_free(p) != checker.is_free(Pose{p.x, p.y, p.theta + kPi});
    differ += checker.is_free(p) != checker.is_free(Pose{p.x, p.y, p.theta + 2 * kTwoPi});
  }
  EXPECT_EQ(differ, 0);
}

// ---- FootprintChecker: hand-made edge cases -------------------------------------------------------------

TEST(FootprintChecker, FootprintTouchingOccupiedCellIsInCollision) {
  // Wall: column 20 (x ∈ [5, 5.25]) from row 8 to row 31.
  std::vector<CellIndex> wall;
  for (int r = 8; r < 32; ++r) wall.push_back({20, r});
  const GridMap map = GridMap::build(raster_world(wall));
  const FootprintChecker checker(map, 1.0, 0.5);
  EXPECT_FALSE(checker.is_free({4.5, 5.0, 0.0}));        // front edge exactly on x = 5
  EXPECT_FALSE(checker.is_free({5.75, 5.0, kPi}));       // from the right: front edge exactly on x = 5.25
  EXPECT_TRUE(checker.is_free({4.5 - 1e-6, 5.0, 0.0}));  // clear by 1e-6
  EXPECT_TRUE(checker.is_free({5.75 + 1e-6, 5.0, kPi}));
  EXPECT_FALSE(checker.is_free({4.5 + 1e-6, 5.0, 0.0}));  // overlapping by 1e-6
  // Sideways against the wall's end: the top of the wall is y = 8, the footprint's side at y = 8.
  EXPECT_FALSE(checker.is_free({5.1, 8.25, 0.0}));
  EXPECT_TRUE(checker.is_free({5.1, 8.25 + 1e-6, 0.0}));
}

TEST(FootprintChecker, ObstacleEdgeOnGridLineAlsoOccupiesTheCellItTouches) {
  // Closed-set rasterization: the rectangle [5, 6] × [2, 8] touches column 19 (x ∈ [4.75, 5]) along x = 5,
  // so the free space ends at x = 4.75, one cell before the exact obstacle.
  MapSpec spec = empty_world();
  spec.obstacles.push_back(RectObstacle{5.0, 2.0, 1.0, 6.0});
  const GridMap map = GridMap::build(spec);
  EXPECT_TRUE(map.occupied(19, 10));
  EXPECT_FALSE(map.occupied(18, 10));
  const FootprintChecker checker(map, 1.0, 0.5);
  EXPECT_FALSE(checker.is_free({4.25, 5.0, 0.0}));  // touches column 19
  EXPECT_TRUE(checker.is_free({4.25 - 1e-6, 5.0, 0.0}));
}

TEST(FootprintChecker, RotatedFootprintBesideCornerIsFreeWhenOnlyItsBoundingBoxOverlaps) {
  // Occupied block: cells (20..23, 20..23), the square [5, 6] × [5, 6]. A square footprint of side 1 at
  // 45° is a diamond of half-diagonal √2/2 whose edges are 0.5 from its centre; centred on the diagonal
  // below-left of the corner (5, 5) at distance d from it, its nearest point to the corner is at d − 0.5.
  std::vector<CellIndex> block;
  for (int c = 20; c < 24; ++c)
    for (int r = 20; r < 24; ++r) block.push_back({c, r});
  const GridMap map = GridMap::build(raster_world(block));
  const FootprintChecker checker(map, 1.0, 1.0);
  const double half_diagonal = std::sqrt(0.5);
  const double gap = 0.01;
  const double offset = (0.5 + gap) / std::sqrt(2.0);  // along each axis
  const Pose pose{5.0 - offset, 5.0 - offset, kPi / 4};
  // The diamond's bounding box reaches x, y up to 5 − offset + √2/2 > 5: it overlaps the block.
  EXPECT_GT(pose.x + half_diagonal, 5.0);
  EXPECT_TRUE(checker.is_free(pose));
  EXPECT_TRUE(brute_force_free(map, pose, 1.0, 1.0));
  const double touching = (0.5 - 1e-6) / std::sqrt(2.0);
  EXPECT_FALSE(checker.is_free({5.0 - touching, 5.0 - touching, kPi / 4}));
}

TEST(FootprintChecker, MapBorderIsAWall) {
  const GridMap map = GridMap::build(empty_world());
  const FootprintChecker checker(map, 1.0, 0.5);
  EXPECT_TRUE(checker.is_free({0.5 + 1e-6, 5.0, 0.0}));   // inside by 1e-6
  EXPECT_FALSE(checker.is_free({0.5, 5.0, 0.0}));         // touching the border
  EXPECT_FALSE(checker.is_free({0.5 - 1e-6, 5.0, 0.0}));  // outside by 1e-6
  EXPECT_TRUE(checker.is_free({5.0, 10.0 - 0.25 - 1e-6, 0.0}));
  EXPECT_FALSE(checker.is_free({5.0, 10.0 - 0.25 + 1e-6, 0.0}));
  EXPECT_TRUE(checker.inside_map({0.5 + 1e-6, 5.0, 0.0}));
  EXPECT_FALSE(checker.inside_map({0.5 - 1e-6, 5.0, 0.0}));
  // Rotated into a corner: the diamond of half-diagonal √2·0.5 (square footprint).
  const FootprintChecker square(map, 1.0, 1.0);
  const double h = std::sqrt(0.5);
  EXPECT_TRUE(square.is_free({h + 1e-6, h + 1e-6, kPi / 4}));
  EXPECT_FALSE(square.is_free({h - 1e-6, 5.0, kPi / 4}));
}

TEST(FootprintChecker, MapRectangleNarrowerThanTheGridStillBoundsTheFootprint) {
  // 10.01 m at 1 m: 11 columns, the last reaching to x = 11. A pose whose cell is two cells from the
  // outside ring passes the distance-field threshold, yet its front (x = 10.49) is past the map edge.
  MapSpec spec;
  spec.width = 10.01;
  spec.height = 10.0;
  spec.resolution = 1.0;
  const GridMap map = GridMap::build(spec);
  ASSERT_EQ(map.cols(), 11);
  const FootprintChecker checker(map, 1.0, 0.02);
  EXPECT_GE(checker.distance_field().squared_cells(9, 5), 4);
  EXPECT_FALSE(checker.is_free({9.99, 5.5, 0.0}));
  EXPECT_TRUE(checker.is_free({9.5, 5.5, 0.0}));
}

TEST(FootprintChecker, PosesFarOutsideOrNotFiniteAreNeverFree) {
  const GridMap map = GridMap::build(empty_world());
  const FootprintChecker checker(map, 1.0, 0.5);
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Pose& p : {Pose{1e6, 5, 0}, Pose{-1e300, -1e300, 1}, Pose{inf, 5, 0}, Pose{5, -inf, 0},
                        Pose{nan, 5, 0}, Pose{5, 5, nan}, Pose{5, 5, inf}}) {
    EXPECT_FALSE(checker.is_free(p)) << p.x << " " << p.y << " " << p.theta;
    EXPECT_FALSE(checker.inside_map(p));
  }
  EXPECT_TRUE(checker.is_free({5, 5, 1e6}));  // a huge but finite heading is just a heading
}

TEST(FootprintChecker, TinyObstacleInCircumscribedCircleButOutsideRectangleIsClear) {
  // Footprint 1 × 0.5 at (5, 5), θ = 0: circumscribed radius 0.559. A 1 cm circle at (5, 5.4) is 0.4 m from
  // the centre but 0.15 m beyond the long side; its cells (0.25 m) reach down to y = 5.25 at most.
  MapSpec spec = empty_world();
  spec.obstacles.push_back(CircleObstacle{5.1, 5.4, 0.01});
  const GridMap map = GridMap::build(spec);
  const FootprintChecker checker(map, 1.0, 0.5);
  ASSERT_TRUE(map.occupied(20, 21));  // [5, 5.25] × [5.25, 5.5]
  EXPECT_LT(std::hypot(0.1, 0.4), checker.circumscribed_radius());
  EXPECT_TRUE(checker.is_free({5.0, 4.9, 0.0}));  // 0.51 m from the circle, 0.1 m below its cell
  EXPECT_TRUE(checker.is_free({5.0, 5.0 - 1e-6, 0.0}));
  EXPECT_FALSE(checker.is_free({5.0, 5.0, 0.0}));      // long side exactly on y = 5.25, the cell's bottom
  EXPECT_FALSE(checker.is_free({5.0, 5.0, kPi / 2}));  // turned, the footprint reaches y = 5.5
}

TEST(FootprintChecker, TinyObstacleInsideFootprintIsACollision) {
  MapSpec spec = empty_world();
  spec.obstacles.push_back(CircleObstacle{5.3, 5.1, 0.001});
  const GridMap map = GridMap::build(spec);
  const FootprintChecker checker(map, 1.0, 0.5);
  EXPECT_FALSE(checker.is_free({5.0, 5.0, 0.3}));
  EXPECT_TRUE(checker.is_free({5.0, 7.0, 0.3}));
}

TEST(FootprintChecker, CentreInOccupiedCellIsRejected) {
  const GridMap map = GridMap::build(raster_world({{20, 20}}));
  const FootprintChecker checker(map, 1.0, 0.5);
  EXPECT_FALSE(checker.is_free({5.1, 5.1, 0.7}));
  EXPECT_TRUE(checker.is_free({7.1, 5.1, 0.7}));
}

TEST(FootprintChecker, ReportsItsFootprint) {
  const GridMap map = GridMap::build(empty_world());
  const FootprintChecker checker(map, 1.0, 0.62);
  EXPECT_DOUBLE_EQ(checker.length(), 1.0);
  EXPECT_DOUBLE_EQ(checker.width(), 0.62);
  EXPECT_DOUBLE_EQ(checker.inscribed_radius(), 0.31);
  EXPECT_DOUBLE_EQ(checker.circumscribed_radius(), std::hypot(0.5, 0.31));
  EXPECT_EQ(&checker.map(), &map);
  const auto corners = checker.footprint_corners({2.0, 3.0, 0.0});
  EXPECT_DOUBLE_EQ(corners[0].x(), 2.5);
  EXPECT_DOUBLE_EQ(corners[0].y(), 3.0 - 0.31);
  EXPECT_THROW(FootprintChecker(map, 0.0, 0.5), std::invalid_argument);
  EXPECT_THROW(FootprintChecker(map, 1.0, std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace quadsteer
