// Internal header, installed because a public header includes it: not part of the stable API (docs/packaging.md).
// Exact Euclidean distance transform of an occupancy grid: Felzenszwalb & Huttenlocher, "Distance
// Transforms of Sampled Functions" (Theory of Computing 8, 2012), the 1-D lower envelope of parabolas
// applied along rows, then along columns. Cells outside the grid count as occupied (the border is a wall).
#pragma once

#include <cstdint>
#include <vector>

#include "quadsteer/kinematics/geometry.hpp"
#include "quadsteer/world/grid_map.hpp"

namespace quadsteer {

class DistanceField {
 public:
  /// Copies the map's geometry; keeps no reference to it.
  /// Throws TimeLimitReached once `deadline` has passed (checked between rows and column blocks).
  explicit DistanceField(const GridMap& map, const Deadline& deadline = {});

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  double resolution() const { return resolution_; }

  /// Squared distance, in cell units and exact, from the centre of (col, row) to the nearest occupied cell
  /// centre, cells outside the grid counting as occupied: 0 on an occupied cell, 1 next to one or on the
  /// grid's outermost ring. 0 for cells outside the grid.
  std::int32_t squared_cells(int col, int row) const {
    return in_grid(col, row) ? squared_[index(col, row)] : 0;
  }
  /// The same in metres: resolution · √squared_cells.
  double distance_at(int col, int row) const;

  /// A lower bound on the distance [m] from the point (x, y) to every occupied cell's closed square and to
  /// the border of the map rectangle; 0 outside the map or in an occupied cell. With D the distance_at of
  /// the point's cell and c that cell's centre:
  ///   clearance = max(0, min(D − |p − c| − res·√2/2,  distance from p to the map border)),
  /// because an occupied square around centre q is within res·√2/2 of q and |p − q| ≥ D − |p − c|.
  double clearance(double x, double y) const;

  /// Row-major squared_cells of the whole grid (index row·cols + col).
  const std::vector<std::int32_t>& squared_cells() const { return squared_; }

 private:
  void transform_rows(const std::vector<std::uint8_t>& occupied, const Deadline& deadline);
  void transform_columns(const Deadline& deadline);
  bool in_grid(int col, int row) const { return col >= 0 && row >= 0 && col < cols_ && row < rows_; }
  std::size_t index(int col, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(cols_) + static_cast<std::size_t>(col);
  }

  Vec2 origin_;
  double resolution_;
  double width_;
  double height_;
  int cols_;
  int rows_;
  std::vector<std::int32_t> squared_;
};

}  // namespace quadsteer
