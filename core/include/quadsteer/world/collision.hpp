// Footprint validity: is the robot's rectangle at a continuous pose clear of every occupied cell and inside
// the map? Quick accept/reject from the distance field, an exact column sweep in between
// (docs/collision.md has the bounds and their proofs).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "quadsteer/kinematics/geometry.hpp"
#include "quadsteer/world/distance_field.hpp"
#include "quadsteer/world/grid_map.hpp"
#include "quadsteer/world/obstacle.hpp"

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
  /// DistanceField and per-column occupancy bits. Throws std::invalid_argument unless length and width
  /// are finite and > 0; TimeLimitReached once `deadline` has passed while its tables are built.
  FootprintChecker(const GridMap& map, double length, double width, const Deadline& deadline = {});

  /// Whether the footprint at `pose` is free (see the class comment). Any pose may be asked about: far
  /// outside the map, or with a non-finite coordinate or heading, it is never free.
  bool is_free(const Pose& pose) const;
  /// The same with the heading's cosine and sine already at hand (they must be those of pose.theta, to
  /// rounding): the search places its samples by rotation instead of trigonometry.
  bool is_free(const OrientedPose& pose) const;

  /// Whether the footprint (grown by the contact margin) lies strictly inside the map rectangle.
  bool inside_map(const Pose& pose) const;

  /// A lower bound [m] on the distance from the footprint at `pose` to every occupied cell and the map border
  /// (0 when none is known): three distance-field lookups, from the disc cover.
  double clearance_lower_bound(const OrientedPose& pose) const;

  /// Whether the convex hull of the footprints at `a` and `b`, each grown by `grow` on every side (and by the
  /// contact margin), is clear of every occupied cell and inside the map. A motion from a to b along which every
  /// footprint point stays within `grow` of the segment between where it is at a and where it is at b sweeps
  /// nothing outside it (docs/collision.md, "Between samples").
  bool hull_is_free(const OrientedPose& a, const OrientedPose& b, double grow) const;

  /// The footprint at a pose, and its corners (counter-clockwise from front-right, OrientedRect order).
  OrientedRect footprint(const Pose& pose) const;
  std::array<Vec2, 4> footprint_corners(const Pose& pose) const { return footprint(pose).corners(); }

  double length() const { return 2.0 * half_length_; }
  double width() const { return 2.0 * half_width_; }
  double inscribed_radius() const { return std::min(half_length_, half_width_); }
  double circumscribed_radius() const { return portable::hypot(half_length_, half_width_); }

  const GridMap& map() const { return *map_; }
  const DistanceField& distance_field() const { return field_; }

 private:
  /// The rotated rectangle grown by the margin, with its corners named by where they lie.
  struct SweepShape;

  /// What the distance field alone says about a pose whose centre is in a given cell.
  enum class QuickAnswer : std::uint64_t { exact_test = 0, free_if_inside_map = 1, collision = 2 };

  QuickAnswer quick_answer(int col, int row) const;
  /// Free or not from the map bounds and the quick table alone; nullopt when the pose is near walls.
  std::optional<bool> quick_verdict(const Pose& pose) const;
  bool is_free_near_walls(const OrientedPose& pose) const;
  bool exact_is_free(const OrientedPose& pose) const;
  bool column_blocked(int col, double y_lo, double y_hi) const;
  /// The column sweep of a convex polygon, `count` (≤ 8) vertices counter-clockwise.
  bool convex_polygon_is_free(const Vec2* vertices, int count) const;
  bool any_occupied_in_column(int col, int row_lo, int row_hi) const;
  void build_quick_answers(const Deadline& deadline);
  void build_column_bits(const Deadline& deadline);

  const GridMap* map_;
  DistanceField field_;
  double half_length_;
  double half_width_;
  double margin_;
  double grown_circumscribed_;  // of the rectangle grown by the margin
  // The grown rectangle cut into disc_count_ equal pieces along its length, each inside a disc of
  // disc_radius_ about its centre: all discs clear ⇒ the rectangle is clear (disc_cover_free).
  int disc_count_ = 1;
  double disc_radius_ = 0.0;
  bool disc_cover_free(const OrientedPose& pose, double extra_clearance) const;

  // Map geometry, copied for the hot path.
  double x0_, y0_, x1_, y1_, resolution_, inverse_resolution_;
  int cols_, rows_;

  // Thresholds on the squared distance (cells²) of the centre's cell: free (if inside the map) at or
  // above, collision at or below (derivations in docs/collision.md).
  std::int32_t accept_squared_;
  std::int32_t reject_squared_;

  // The hot path reads only these two compact tables (40 KB and 22 KB for 400 × 400 cells), so they stay
  // in cache where the 640 KB distance field would not.
  /// 2-bit QuickAnswer per cell, 32 cells per word, row-major.
  std::vector<std::uint64_t> quick_answers_;
  /// Occupancy bits column by column: bit (row mod 64) of word [col·words_per_column_ + row/64].
  std::vector<std::uint64_t> column_bits_;
  int words_per_column_;
};

}  // namespace quadsteer
