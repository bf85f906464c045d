// Map description (MapSpec, plain data from a scenario) and its occupancy grid.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "quadsteer/common/deadline.hpp"
#include "quadsteer/kinematics/geometry.hpp"
#include "quadsteer/world/obstacle.hpp"

namespace quadsteer {

/// A map before rasterization: its extent, cell size, and either exact obstacles, an occupancy raster
/// (from a ROS map image), or both (the obstacles are drawn on top of the raster).
struct MapSpec {
  double width = 0.0;       ///< extent along x [m]
  double height = 0.0;      ///< extent along y [m]
  double resolution = 0.05; ///< cell size [m]
  Vec2 origin{0.0, 0.0};    ///< world coordinates of the map's lower-left corner
  std::vector<Obstacle> obstacles;

  /// Optional raster, raster_cols × raster_rows cells of `resolution`, row 0 at the bottom (y = origin.y);
  /// 1 = occupied, 0 = free (unknown cells are stored as occupied).
  int raster_cols = 0;
  int raster_rows = 0;
  std::vector<std::uint8_t> raster;
};

/// A grid cell: `col` counts along x from the map's left edge, `row` along y from its bottom edge.
struct CellIndex {
  int col = 0;
  int row = 0;
};

/// The occupancy grid of a MapSpec (rules in docs/collision.md).
///  - Size: cols = ⌈width/resolution⌉, rows = ⌈height/resolution⌉, a quotient within 1e-9 of an integer
///    counting as that integer (20 m at 0.05 m is 400 cells despite rounding). When the size is not a
///    multiple of the resolution the last column/row reaches past the map rectangle; is_free-style
///    queries still stop at the map rectangle itself.
///  - Cell (c, r) is the closed square [x0 + c·res, x0 + (c+1)·res] × [y0 + r·res, y0 + (r+1)·res].
///  - A cell is occupied when the raster marks it, or when its closed square shares a point with a closed
///    obstacle — merely touching an edge or corner counts. Rectangles are rasterized exactly (comparisons
///    only); circles and polygons are grown by contact_margin() first, so floating-point rounding can only
///    add cells, never lose one.
///  - Outside the grid everything counts as occupied: the map border is a wall.
class GridMap {
 public:
  /// Rasterizes `spec`. The raster, if any, is copied where it overlaps the grid. Throws
  /// std::invalid_argument for a non-finite or non-positive size or resolution, a non-finite origin or
  /// obstacle coordinate, a raster whose length is not raster_cols × raster_rows, or a grid larger than
  /// kMaxCells. Throws TimeLimitReached once `deadline` has passed (checked between rows and obstacles).
  static GridMap build(const MapSpec& spec, const Deadline& deadline = {});

  /// Largest grid build() accepts (8192 × 8192 cells).
  static constexpr long long kMaxCells = 8192LL * 8192LL;

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  double resolution() const { return spec_.resolution; }
  const Vec2& origin() const { return spec_.origin; }
  /// The map rectangle [origin.x, origin.x + width] × [origin.y, origin.y + height] (MapSpec's extent).
  double width() const { return spec_.width; }
  double height() const { return spec_.height; }
  const MapSpec& spec() const { return spec_; }
  const std::vector<Obstacle>& obstacles() const { return spec_.obstacles; }

  bool in_grid(int col, int row) const { return col >= 0 && row >= 0 && col < cols_ && row < rows_; }
  /// Outside the grid counts as occupied.
  bool occupied(int col, int row) const { return !in_grid(col, row) || cells_[index(col, row)] != 0; }
  /// Row-major occupancy (index row·cols + col, row 0 at the bottom), 1 = occupied.
  const std::vector<std::uint8_t>& cells() const { return cells_; }

  /// World x of the vertical grid line i (cell c spans lines c and c+1); the one formula every
  /// cell-boundary comparison uses.
  double grid_line_x(int i) const { return spec_.origin.x() + i * spec_.resolution; }
  double grid_line_y(int j) const { return spec_.origin.y() + j * spec_.resolution; }
  AlignedBox cell_box(int col, int row) const {
    return {grid_line_x(col), grid_line_y(row), grid_line_x(col + 1), grid_line_y(row + 1)};
  }
  Vec2 cell_center(int col, int row) const {
    return {spec_.origin.x() + (col + 0.5) * spec_.resolution, spec_.origin.y() + (row + 0.5) * spec_.resolution};
  }
  /// The cell containing (x, y) (by ⌊(x − x0)/res⌋), possibly outside the grid; far-away or non-finite
  /// coordinates are clamped to one cell beyond the grid.
  CellIndex cell_of(double x, double y) const;
  /// Whether (x, y) lies in the closed map rectangle.
  bool in_map(double x, double y) const {
    return x >= spec_.origin.x() && x <= spec_.origin.x() + spec_.width && y >= spec_.origin.y() &&
           y <= spec_.origin.y() + spec_.height;
  }

  /// Width of the safety band [m] that absorbs floating-point rounding in slanted and curved geometry:
  /// 1e-9 m, scaled up in proportion for maps more than 1 km from the world origin.
  double contact_margin() const { return contact_margin_; }

 private:
  GridMap() = default;
  std::size_t index(int col, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(cols_) + static_cast<std::size_t>(col);
  }

  MapSpec spec_;
  int cols_ = 0;
  int rows_ = 0;
  double contact_margin_ = 1e-9;
  std::vector<std::uint8_t> cells_;
};

}  // namespace quadsteer
