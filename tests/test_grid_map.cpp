// GridMap (size, raster, conservative rasterization from exact geometry) and DistanceField (exact EDT,
// safe clearance bound), each checked against brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "quadsteer/world/distance_field.hpp"
#include "quadsteer/world/grid_map.hpp"
#include "quadsteer/world/obstacle.hpp"

namespace quadsteer {
namespace {

MapSpec blank(double width, double height, double resolution, Vec2 origin = {0.0, 0.0}) {
  MapSpec spec;
  spec.width = width;
  spec.height = height;
  spec.resolution = resolution;
  spec.origin = origin;
  return spec;
}

/// A polygon shaped like a comb: a spine along the bottom and `teeth` upward teeth (very non-convex).
PolygonObstacle comb(Vec2 at, double tooth_width, double tooth_height, int teeth) {
  PolygonObstacle p;
  const double spine = 0.3 * tooth_height;
  p.points.push_back(at);
  p.points.push_back(at + Vec2{(2 * teeth - 1) * tooth_width, 0.0});
  for (int t = teeth - 1; t >= 0; --t) {
    const double right = at.x() + (2 * t + 1) * tooth_width, left = at.x() + 2 * t * tooth_width;
    p.points.push_back({right, at.y() + tooth_height});
    p.points.push_back({left, at.y() + tooth_height});
    if (t > 0) {
      p.points.push_back({left, at.y() + spine});
      p.points.push_back({left - tooth_width, at.y() + spine});
    }
  }
  return p;
}

/// Random rectangles, circles, combs and rotated stars on a 6 m × 4 m map with an odd origin, some
/// reaching past the map's edge.
MapSpec random_shapes(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(-2.0, 5.0), uy(0.5, 5.5), size(0.01, 1.2), angle(0, kTwoPi);
  MapSpec spec = blank(6.0, 4.0, 0.07, {-1.3, 0.7});
  for (int i = 0; i < 10; ++i) spec.obstacles.push_back(RectObstacle{ux(rng), uy(rng), size(rng), size(rng)});
  for (int i = 0; i < 10; ++i) spec.obstacles.push_back(CircleObstacle{ux(rng), uy(rng), 0.5 * size(rng)});
  for (int i = 0; i < 4; ++i)
    spec.obstacles.push_back(comb({ux(rng), uy(rng)}, 0.1 * size(rng) + 0.02, size(rng), 4));
  for (int i = 0; i < 6; ++i) {
    PolygonObstacle star;
    const Vec2 c{ux(rng), uy(rng)};
    const double phase = angle(rng);
    for (int k = 0; k < 8; ++k) {
      const double a = phase + kTwoPi * k / 8;
      star.points.push_back(c + (k % 2 ? 0.3 : 1.0) * size(rng) * Vec2{std::cos(a), std::sin(a)});
    }
    spec.obstacles.push_back(star);
  }
  return spec;
}

bool touches_any(const GridMap& map, int col, int row) {
  for (const Obstacle& o : map.obstacles()) {
    if (touches(o, map.cell_box(col, row))) return true;
  }
  return false;
}

// ---- Size and accessors ---------------------------------------------------------------------------------

TEST(GridMap, SizeIsCeilingOfExtentOverResolutionToleratingRounding) {
  const GridMap paper = GridMap::build(blank(20.0, 20.0, 0.05));
  EXPECT_EQ(paper.cols(), 400);
  EXPECT_EQ(paper.rows(), 400);
  const GridMap odd = GridMap::build(blank(20.02, 0.9, 0.1));
  EXPECT_EQ(odd.cols(), 201);  // the last column reaches past the map rectangle
  EXPECT_EQ(odd.rows(), 9);
  const GridMap sevenths = GridMap::build(blank(2.1, 1.05, 0.3));
  EXPECT_EQ(sevenths.cols(), 7);  // 2.1/0.3 = 7.000000000000001 in binary, still 7
  EXPECT_EQ(sevenths.rows(), 4);  // 1.05/0.3 = 3.5
  const GridMap tiny = GridMap::build(blank(0.01, 0.01, 0.05));
  EXPECT_EQ(tiny.cols(), 1);
  EXPECT_EQ(tiny.rows(), 1);
  EXPECT_DOUBLE_EQ(odd.width(), 20.02);
  EXPECT_DOUBLE_EQ(odd.resolution(), 0.1);
}

TEST(GridMap, RejectsInvalidSpecs) {
  EXPECT_THROW(GridMap::build(blank(0.0, 1.0, 0.05)), std::invalid_argument);
  EXPECT_THROW(GridMap::build(blank(1.0, 1.0, -0.05)), std::invalid_argument);
  EXPECT_THROW(GridMap::build(blank(std::nan(""), 1.0, 0.05)), std::invalid_argument);
  EXPECT_THROW(GridMap::build(blank(1e6, 1e6, 0.01)), std::invalid_argument);  // 10^16 cells
  MapSpec bad_raster = blank(1.0, 1.0, 0.5);
  bad_raster.raster_cols = 2;
  bad_raster.raster_rows = 2;
  bad_raster.raster = {0, 1, 0};
  EXPECT_THROW(GridMap::build(bad_raster), std::invalid_argument);
  MapSpec bad_obstacle = blank(1.0, 1.0, 0.5);
  bad_obstacle.obstacles.push_back(CircleObstacle{std::numeric_limits<double>::infinity(), 0.0, 1.0});
  EXPECT_THROW(GridMap::build(bad_obstacle), std::invalid_argument);
}

TEST(GridMap, RasterIsCopiedRowZeroAtTheBottom) {
  MapSpec spec = blank(1.5, 1.0, 0.5);  // 3 × 2
  spec.raster_cols = 3;
  spec.raster_rows = 2;
  spec.raster = {1, 0, 0,   // row 0 (bottom)
                 0, 0, 7};  // row 1; any non-zero value is occupied
  const GridMap map = GridMap::build(spec);
  EXPECT_TRUE(map.occupied(0, 0));
  EXPECT_FALSE(map.occupied(1, 0));
  EXPECT_FALSE(map.occupied(0, 1));
  EXPECT_TRUE(map.occupied(2, 1));
  EXPECT_EQ(map.cells()[5], 1);
}

TEST(GridMap, OutsideTheGridCountsAsOccupied) {
  const GridMap map = GridMap::build(blank(2.0, 1.0, 0.5));
  EXPECT_FALSE(map.occupied(0, 0));
  EXPECT_FALSE(map.occupied(3, 1));
  EXPECT_TRUE(map.occupied(-1, 0));
  EXPECT_TRUE(map.occupied(4, 0));
  EXPECT_TRUE(map.occupied(0, 2));
  EXPECT_TRUE(map.occupied(0, -1));
}

TEST(GridMap, WorldAndCellConversionsAgree) {
  const GridMap map = GridMap::build(blank(3.0, 2.0, 0.25, {-1.0, 4.0}));
  const CellIndex c = map.cell_of(-0.9, 4.3);
  EXPECT_EQ(c.col, 0);
  EXPECT_EQ(c.row, 1);
  EXPECT_EQ(map.cell_of(-1.1, 3.9).col, -1);
  EXPECT_EQ(map.cell_of(1e300, 0).col, map.cols());  // clamped one beyond the grid
  EXPECT_EQ(map.cell_of(std::nan(""), 0).col, -1);
  const Vec2 centre = map.cell_center(2, 3);
  EXPECT_DOUBLE_EQ(centre.x(), -1.0 + 2.5 * 0.25);
  EXPECT_DOUBLE_EQ(centre.y(), 4.0 + 3.5 * 0.25);
  const AlignedBox box = map.cell_box(2, 3);
  EXPECT_DOUBLE_EQ(box.x_min, -0.5);
  EXPECT_DOUBLE_EQ(box.x_max, -0.25);
  EXPECT_DOUBLE_EQ(box.y_min, 4.75);
  EXPECT_DOUBLE_EQ(box.y_max, 5.0);
  EXPECT_TRUE(map.in_map(2.0, 6.0));
  EXPECT_FALSE(map.in_map(2.0, 6.0 + 1e-9));
}

// ---- Rasterization ----------------------------------------------------------------------------------

TEST(GridMap, EveryCellTouchingAnObstacleIsOccupiedAndNoOtherIs) {
  for (unsigned seed : {1u, 2u, 3u, 4u}) {
    const GridMap map = GridMap::build(random_shapes(seed));
    int missing = 0, extra = 0, occupied = 0;
    for (int c = 0; c < map.cols(); ++c) {
      for (int r = 0; r < map.rows(); ++r) {
        const bool exact = touches_any(map, c, r);
        missing += exact && !map.occupied(c, r);
        extra += !exact && map.occupied(c, r);
        occupied += map.occupied(c, r);
      }
    }
    EXPECT_EQ(missing, 0) << "seed " << seed;
    // Circles and polygons are grown by 1 nm against rounding; no random cell lies that close.
    EXPECT_EQ(extra, 0) << "seed " << seed;
    EXPECT_GT(occupied, 200) << "seed " << seed;
  }
}

TEST(GridMap, EveryPointInsideAnObstacleLiesInAnOccupiedCell) {
  // Independent of touches(): sample points of each obstacle's bounding box, keep those the obstacle
  // contains, and look up the cell containing them.
  const GridMap map = GridMap::build(random_shapes(9));
  std::mt19937 rng(1);
  int tested = 0, missing = 0;
  for (const Obstacle& o : map.obstacles()) {
    const AlignedBox b = bounding_box(o);
    std::uniform_real_distribution<double> ux(b.x_min, b.x_max), uy(b.y_min, b.y_max);
    for (int i = 0; i < 2000; ++i) {
      const Vec2 p{ux(rng), uy(rng)};
      if (!contains(o, p) || !map.in_map(p.x(), p.y())) continue;
      const CellIndex c = map.cell_of(p.x(), p.y());
      if (!map.in_grid(c.col, c.row)) continue;
      ++tested;
      missing += !map.occupied(c.col, c.row);
    }
  }
  EXPECT_EQ(missing, 0);
  EXPECT_GT(tested, 10000);
}

TEST(GridMap, GridAlignedRectangleOccupiesExactlyTheCellsItTouches) {
  // [1, 2] × [0.5, 1.5] at 0.25 m: interior columns 4..7, plus columns 3 and 8 that touch its left and
  // right sides (closed sets); rows 2..5 plus 1 and 6.
  MapSpec spec = blank(4.0, 3.0, 0.25);
  spec.obstacles.push_back(RectObstacle{1.0, 0.5, 1.0, 1.0});
  const GridMap map = GridMap::build(spec);
  for (int c = 0; c < map.cols(); ++c) {
    for (int r = 0; r < map.rows(); ++r) {
      const bool expected = c >= 3 && c <= 8 && r >= 1 && r <= 6;
      EXPECT_EQ(map.occupied(c, r), expected) << c << "," << r;
    }
  }
}

TEST(GridMap, RandomGridAlignedRectanglesOccupyNoCellTheyDoNotTouch) {
  std::mt19937 rng(5);
  MapSpec spec = blank(10.0, 10.0, 0.125);
  for (int i = 0; i < 30; ++i) {
    const double x = 0.125 * static_cast<int>(rng() % 90), y = 0.125 * static_cast<int>(rng() % 90);
    spec.obstacles.push_back(RectObstacle{x, y, 0.125 * (1 + rng() % 12), 0.125 * (1 + rng() % 12)});
  }
  const GridMap map = GridMap::build(spec);
  int mismatches = 0;
  for (int c = 0; c < map.cols(); ++c)
    for (int r = 0; r < map.rows(); ++r) mismatches += map.occupied(c, r) != touches_any(map, c, r);
  EXPECT_EQ(mismatches, 0);
}

TEST(GridMap, ConcavePolygonLeavesItsNotchesFree) {
  MapSpec spec = blank(4.0, 2.0, 0.1);
  spec.obstacles.push_back(comb({0.55, 0.25}, 0.5, 1.0, 3));  // teeth 0.5 wide, gaps 0.5 wide
  const GridMap map = GridMap::build(spec);
  // Gap between the first two teeth: x ∈ [1.05, 1.55], above the spine (y > 0.55).
  EXPECT_FALSE(map.occupied(12, 9));  // [1.2, 1.3] × [0.9, 1.0]
  EXPECT_TRUE(map.occupied(8, 9));    // inside the first tooth
  EXPECT_TRUE(map.occupied(12, 3));   // the spine
  EXPECT_TRUE(map.occupied(10, 9));   // [1.0, 1.1] straddles the tooth's right side at 1.05
}

TEST(GridMap, ShapesPartlyOutsideTheMapAreClipped) {
  MapSpec spec = blank(2.0, 2.0, 0.1);
  spec.obstacles.push_back(CircleObstacle{0.0, 0.0, 0.35});
  spec.obstacles.push_back(PolygonObstacle{{Vec2{1.5, 1.5}, Vec2{5.0, 1.5}, Vec2{1.5, 5.0}}});
  spec.obstacles.push_back(RectObstacle{-10.0, -10.0, 5.0, 5.0});  // wholly outside
  const GridMap map = GridMap::build(spec);
  EXPECT_TRUE(map.occupied(0, 0));
  EXPECT_TRUE(map.occupied(2, 2));   // [0.2, 0.3]²: corner at distance 0.283 < 0.35
  EXPECT_FALSE(map.occupied(3, 3));  // [0.3, 0.4]²: corner at distance 0.424
  EXPECT_TRUE(map.occupied(19, 19));
  EXPECT_TRUE(map.occupied(15, 19));
  EXPECT_FALSE(map.occupied(10, 10));
}

TEST(GridMap, ObstacleSmallerThanACellOccupiesItsCell) {
  MapSpec spec = blank(2.0, 2.0, 0.1);
  spec.obstacles.push_back(CircleObstacle{0.55, 0.55, 0.001});
  spec.obstacles.push_back(PolygonObstacle{{Vec2{1.51, 1.51}, Vec2{1.52, 1.51}, Vec2{1.515, 1.52}}});
  spec.obstacles.push_back(RectObstacle{1.02, 0.31, 0.0, 0.0});  // a point
  const GridMap map = GridMap::build(spec);
  int occupied = 0;
  for (std::uint8_t v : map.cells()) occupied += v;
  EXPECT_EQ(occupied, 3);
  EXPECT_TRUE(map.occupied(5, 5));
  EXPECT_TRUE(map.occupied(15, 15));
  EXPECT_TRUE(map.occupied(10, 3));
}

TEST(GridMap, BuildsTheLargestSupportedSizeClass) {
  MapSpec spec = blank(200.0, 200.0, 0.05);  // 4000 × 4000
  spec.obstacles.push_back(CircleObstacle{100.0, 100.0, 50.0});
  spec.obstacles.push_back(comb({10.0, 10.0}, 1.0, 30.0, 20));
  const GridMap map = GridMap::build(spec);
  EXPECT_EQ(map.cols(), 4000);
  EXPECT_EQ(map.rows(), 4000);
  EXPECT_TRUE(map.occupied(2000, 2000));
  EXPECT_FALSE(map.occupied(3900, 100));
  EXPECT_EQ(map.obstacles().size(), 2u);
  EXPECT_EQ(map.spec().width, 200.0);
}

// ---- Distance field ------------------------------------------------------------------------------------

/// Brute force: min over occupied cells and the ring of cells just outside the grid.
std::int32_t brute_squared(const GridMap& map, int col, int row) {
  std::int32_t best = std::numeric_limits<std::int32_t>::max();
  for (int c = -1; c <= map.cols(); ++c) {
    for (int r = -1; r <= map.rows(); ++r) {
      if (!map.occupied(c, r)) continue;
      best = std::min(best, (c - col) * (c - col) + (r - row) * (r - row));
    }
  }
  return best;
}

MapSpec random_raster(std::mt19937& rng, int cols, int rows, double density) {
  MapSpec spec = blank(cols * 0.5, rows * 0.5, 0.5);
  spec.raster_cols = cols;
  spec.raster_rows = rows;
  std::bernoulli_distribution occupied(density);
  for (int i = 0; i < cols * rows; ++i) spec.raster.push_back(occupied(rng));
  return spec;
}

TEST(DistanceField, SquaredDistancesEqualBruteForceOnRandomGrids) {
  std::mt19937 rng(17);
  int grids = 0;
  for (int cols : {1, 2, 3, 7, 16, 31})
    for (int rows : {1, 2, 5, 13, 40})
      for (double density : {0.0, 0.02, 0.2, 0.6, 1.0}) {
        const GridMap map = GridMap::build(random_raster(rng, cols, rows, density));
        const DistanceField field(map);
        ASSERT_EQ(field.cols(), cols);
        for (int c = 0; c < cols; ++c)
          for (int r = 0; r < rows; ++r)
            ASSERT_EQ(field.squared_cells(c, r), brute_squared(map, c, r))
                << cols << "x" << rows << " p=" << density << " at " << c << "," << r;
        ++grids;
      }
  EXPECT_EQ(grids, 150);
}

TEST(DistanceField, SquaredDistancesEqualBruteForceOnLargerSparseGrid) {
  std::mt19937 rng(23);
  const GridMap map = GridMap::build(random_raster(rng, 97, 61, 0.003));
  const DistanceField field(map);
  for (int c = 0; c < map.cols(); ++c)
    for (int r = 0; r < map.rows(); ++r) ASSERT_EQ(field.squared_cells(c, r), brute_squared(map, c, r));
}

TEST(DistanceField, BorderIsAWallAndDistancesAreInMetres) {
  const GridMap map = GridMap::build(blank(2.5, 1.5, 0.25));  // 10 × 6, empty
  const DistanceField field(map);
  EXPECT_EQ(field.squared_cells(0, 0), 1);
  EXPECT_EQ(field.squared_cells(4, 2), 9);  // three cells from the bottom padding row
  EXPECT_DOUBLE_EQ(field.distance_at(4, 2), 0.75);
  EXPECT_EQ(field.squared_cells(-1, 0), 0);
  EXPECT_DOUBLE_EQ(field.distance_at(10, 0), 0.0);
}

TEST(DistanceField, ClearanceIsALowerBoundWithinOneAndAHalfDiagonalsOfTheTruth) {
  const GridMap map = GridMap::build(random_shapes(31));
  const DistanceField field(map);
  std::vector<AlignedBox> occupied;
  for (int c = 0; c < map.cols(); ++c)
    for (int r = 0; r < map.rows(); ++r)
      if (map.occupied(c, r)) occupied.push_back(map.cell_box(c, r));
  const Vec2 o = map.origin();
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> ux(o.x() - 0.2, o.x() + map.width() + 0.2),
      uy(o.y() - 0.2, o.y() + map.height() + 0.2);
  const double slack = 1.5 * std::sqrt(2.0) * map.resolution();
  int exceeded = 0, loose = 0;
  for (int i = 0; i < 3000; ++i) {
    const double x = ux(rng), y = uy(rng);
    double truth =
        std::min(std::min(x - o.x(), o.x() + map.width() - x), std::min(y - o.y(), o.y() + map.height() - y));
    truth = std::max(truth, 0.0);
    for (const AlignedBox& b : occupied) {
      const double dx = std::max({b.x_min - x, 0.0, x - b.x_max}),
                   dy = std::max({b.y_min - y, 0.0, y - b.y_max});
      truth = std::min(truth, std::hypot(dx, dy));
    }
    const double bound = field.clearance(x, y);
    exceeded += bound > truth;
    loose += bound < truth - slack - 1e-12;
  }
  EXPECT_EQ(exceeded, 0);
  EXPECT_EQ(loose, 0);
}

TEST(DistanceField, ClearanceIsZeroOutsideTheMapAndInOccupiedCells) {
  MapSpec spec = blank(2.0, 2.0, 0.25);
  spec.obstacles.push_back(RectObstacle{0.9, 0.9, 0.2, 0.2});
  const GridMap map = GridMap::build(spec);
  const DistanceField field(map);
  EXPECT_EQ(field.clearance(1.0, 1.0), 0.0);
  EXPECT_EQ(field.clearance(-0.1, 1.0), 0.0);
  EXPECT_EQ(field.clearance(2.0, 1.0), 0.0);
  EXPECT_EQ(field.clearance(std::nan(""), 1.0), 0.0);
  EXPECT_GT(field.clearance(0.3, 0.3), 0.0);
}

}  // namespace
}  // namespace quadsteer
