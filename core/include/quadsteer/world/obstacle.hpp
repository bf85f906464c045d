// Exact obstacle geometry as given in scenario files (before rasterization).
// Used to build the occupancy grid and, in tests, to check footprints against the true shapes.
#pragma once

#include <array>
#include <variant>
#include <vector>

#include "quadsteer/kinematics/geometry.hpp"

namespace quadsteer {

/// Axis-aligned rectangle; (x, y) is its lower-left corner.
struct RectObstacle {
  double x = 0, y = 0, w = 0, h = 0;
};

struct CircleObstacle {
  double x = 0, y = 0, r = 0;
};

/// Simple polygon (may be non-convex), vertices in order, at least three.
struct PolygonObstacle {
  std::vector<Vec2> points;
};

using Obstacle = std::variant<RectObstacle, CircleObstacle, PolygonObstacle>;

// ---- Exact shape predicates ---------------------------------------------------------------------------
// Every shape is a closed set (boundary included): two shapes that merely touch intersect. A RectObstacle
// spans [x, x+w] × [y, y+h] as evaluated in double; negative sizes and radii give the empty set. A polygon
// is its boundary plus the points the even-odd rule puts inside; with fewer than three points it is the
// polyline (or point) through them. The predicates add no tolerance (they are exact up to floating-point
// rounding); rasterization adds its own safety margin on top (world/grid_map.hpp).

/// A closed axis-aligned box [x_min, x_max] × [y_min, y_max], e.g. one grid cell's square.
struct AlignedBox {
  double x_min = 0, y_min = 0, x_max = 0, y_max = 0;
};

/// A closed rectangle of half sizes (half_length along the heading θ, half_width across it) about `center`:
/// the robot footprint at a pose.
struct OrientedRect {
  Vec2 center{0.0, 0.0};
  double theta = 0.0;
  double half_length = 0.0;
  double half_width = 0.0;

  /// Counter-clockwise from front-right: (+l, −w), (+l, +w), (−l, +w), (−l, −w) in the body frame.
  std::array<Vec2, 4> corners() const;
};

/// The smallest closed box containing the obstacle (empty obstacles give x_min > x_max).
AlignedBox bounding_box(const Obstacle& obstacle);

/// Whether the closed obstacle contains the point.
bool contains(const Obstacle& obstacle, const Vec2& point);

/// Whether the closed box and the closed obstacle share a point (the rasterization rule for one cell).
bool touches(const Obstacle& obstacle, const AlignedBox& box);

/// Whether the closed rectangle and the closed obstacle share a point: SAT for rectangles, the closest
/// point for circles, edge crossings plus containment for (possibly non-convex) polygons.
bool intersects(const OrientedRect& rect, const Obstacle& obstacle);
bool intersects(const OrientedRect& rect, const AlignedBox& box);

}  // namespace quadsteer
