// Footprint validity: is the robot's rectangle at a continuous pose clear of every occupied cell and inside
// the map? Quick accept/reject from the distance field, an exact column sweep in between
// (docs/collision.md has the bounds and their proofs).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "quadsteer/distance_field.hpp"
#include "quadsteer/geometry.hpp"
#include "quadsteer/grid_map.hpp"
#include "quadsteer/obstacle.hpp"

namespace quadsteer {

/// Checks the closed length × width rectangle centred on a pose, its length along the heading.
/// A pose is free when the rectangle shares no point with any occupied cell's closed square and lies
/// strictly inside the map rectangle: touching a wall, or the map border, is a collision. To absorb
/// floating-point rounding the rectangle is grown by the map's contact_margin() (1 nm on ordinary maps)
/// on every side, so poses closer than that to contact also count as collisions; nothing else is
/// approximated, whatever the heading.
class FootprintChecker {
 public:
  /// Keeps a reference to `map`, which must outlive the checker (World owns both); builds its own
  /// DistanceField and per-column occupancy runs. Throws std::invalid_argument unless length and width
  /// are finite and > 0.
  FootprintChecker(const GridMap& map, double length, double width);

  /// Whether the footprint at `pose` is free (see the class comment). Any pose may be asked about: far
  /// outside the map, or with a non-finite coordinate or heading, it is never free.
  bool is_free(const Pose& pose) const;

  /// Whether the footprint (grown by the contact margin) lies strictly inside the map rectangle.
  bool inside_map(const Pose& pose) const;

  /// The footprint at a pose, and its corners (counter-clockwise from front-right, OrientedRect order).
  OrientedRect footprint(const Pose& pose) const;
  std::array<Vec2, 4> footprint_corners(const Pose& pose) const { return footprint(pose).corners(); }

  double length() const { return 2.0 * half_length_; }
  double width() const { return 2.0 * half_width_; }
  double inscribed_radius() const { return std::min(half_length_, half_width_); }
  double circumscribed_radius() const { return std::hypot(half_length_, half_width_); }

  const GridMap& map() const { return *map_; }
  const DistanceField& distance_field() const { return field_; }

 private:
  /// The rotated rectangle grown by the margin, with its corners named by where they lie.
  struct SweepShape;

  bool quick_accept(const Pose& pose, std::int32_t squared_cells) const;
  bool exact_is_free(const Pose& pose) const;
  bool column_blocked(int col, double y_lo, double y_hi) const;
  bool any_occupied_in_column(int col, int row_lo, int row_hi) const;

  const GridMap* map_;
  DistanceField field_;
  double half_length_;
  double half_width_;
  double margin_;
  double grown_circumscribed_;  // of the rectangle grown by the margin

  // Map geometry, copied for the hot path.
  double x0_, y0_, x1_, y1_, resolution_, inverse_resolution_;
  int cols_, rows_;

  // Quick tests on the squared distance (cells²) of the centre's cell: accept at or above, reject at or
  // below (derivations in docs/collision.md).
  std::int32_t accept_squared_;
  std::int32_t reject_squared_;

  /// Row-major like the grid: free_run_[row·cols + col] = free cells from (col, row) upwards, capped at
  /// 65535. A column's rows [lo, hi] are free iff lo + free_run ≥ hi + 1 (one look-up, two if capped).
  std::vector<std::uint16_t> free_run_;
};

}  // namespace quadsteer
