#include "quadsteer/plan/path_check.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <variant>

#include "quadsteer/search/primitives.hpp"

namespace quadsteer {

namespace {

constexpr double kJoinTolerance = 1e-6;  ///< [m, rad] pieces meet within this

std::string pose_text(const Pose& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g, %.6g)", p.x, p.y, p.theta);
  return buf;
}

bool finite(const Pose& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta); }

bool same_pose(const Pose& a, const Pose& b) { return poses_within(a, b, kJoinTolerance); }

/// Whether the robot rectangle at `p` (not grown) lies inside the map and shares no point with any obstacle's
/// exact shape or any occupied raster cell. The occupancy grid covers every obstacle, so a pose the grid
/// checker accepts is exactly free; only the others need the exact shapes (near walls: a footprint may clip a
/// conservatively rasterized cell between the poses the search checked without touching the obstacle).
bool exactly_free(const World& world, const Pose& p) {
  if (world.footprint().is_free(p)) return true;
  const MapSpec& map = world.map().spec();
  const OrientedRect rect = world.footprint().footprint(p);
  AlignedBox box{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                 -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const Vec2& c : rect.corners())
    box = {std::min(box.x_min, c.x()), std::min(box.y_min, c.y()), std::max(box.x_max, c.x()),
           std::max(box.y_max, c.y())};
  if (!(box.x_min > map.origin.x() && box.x_max < map.origin.x() + map.width && box.y_min > map.origin.y() &&
        box.y_max < map.origin.y() + map.height))
    return false;
  for (const Obstacle& o : map.obstacles) {
    const AlignedBox b = bounding_box(o);
    if (b.x_max < box.x_min || b.x_min > box.x_max || b.y_max < box.y_min || b.y_min > box.y_max) continue;
    if (intersects(rect, o)) return false;
  }
  if (!map.raster.empty()) {
    const double res = map.resolution;
    const int c0 = std::max(0, static_cast<int>(std::floor((box.x_min - map.origin.x()) / res)));
    const int c1 = std::min(map.raster_cols - 1, static_cast<int>(std::floor((box.x_max - map.origin.x()) / res)));
    const int r0 = std::max(0, static_cast<int>(std::floor((box.y_min - map.origin.y()) / res)));
    const int r1 = std::min(map.raster_rows - 1, static_cast<int>(std::floor((box.y_max - map.origin.y()) / res)));
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) {
        if (!map.raster[static_cast<std::size_t>(r) * map.raster_cols + c]) continue;
        if (intersects(rect, world.map().cell_box(c, r))) return false;
      }
  }
  return true;
}

/// Whether the footprint stays free all along a piece, not only at its waypoints: certified on the occupancy grid
/// (piece_is_free, docs/collision.md "Between samples"), or — where the grid's conservative raster refuses it — every
/// pose 1 mm of footprint travel apart exactly free.
bool piece_exactly_free(const World& world, const MotionPiece& piece) {
  if (piece_is_free(world, piece)) return true;
  const double travel = footprint_travel(piece, world.robot().circumscribed_radius());
  const int n = saturating_int(std::ceil(travel / 1e-3), 1, 100'000'000);
  for (int k = 1; k <= n; ++k)
    if (!exactly_free(world, piece.pose_at(piece.length() * k / n))) return false;
  return true;
}

/// Whether a piece keeps its mode's kinematic limits.
std::optional<std::string> piece_limits(const MotionPiece& piece, const Robot& robot) {
  const Motion& m = piece.motion;
  if (!(m.length >= 0) || !std::isfinite(m.length)) return "a piece has length " + std::to_string(m.length);
  switch (m.mode) {
    case Mode::ackermann:
    case Mode::lateral:
      if (std::abs(m.steer) > robot.params().max_steer + 1e-9) return "a piece steers beyond max_steer";
      if (std::abs(piece.yaw_rate) > robot.max_curvature(m.mode) * (1 + 1e-9)) return "a piece turns too sharply";
      break;
    case Mode::parallel:
      if (piece.yaw_rate != 0.0) return "a parallel piece turns the heading";
      break;
    case Mode::spin:
      if (piece.translates) return "a spin piece moves the centre";
      break;
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> check_path(const Path& path, const Pose& start, Mode start_mode, const Goal& goal,
                                      const World& world) {
  if (path.waypoints.empty()) return "the path has no waypoints";
  const Waypoint& first = path.waypoints.front();
  if (!same_pose(first.pose, start) || first.mode != start_mode)
    return "the path starts at " + pose_text(first.pose) + ", not at the start " + pose_text(start);

  Pose at = start;
  Mode mode = start_mode;
  for (const PathElement& element : path.elements) {
    if (const auto* sw = std::get_if<ModeSwitch>(&element)) {
      if (sw->from != mode || !same_pose(sw->pose, at)) return "a mode switch is not where the path is";
      mode = sw->to;
      continue;
    }
    const MotionPiece& piece = std::get<MotionPiece>(element);
    if (piece.motion.mode != mode) return "a piece is driven in a mode the robot is not in";
    if (!same_pose(piece.start, at)) return "a piece starts at " + pose_text(piece.start) + ", away from " + pose_text(at);
    if (auto wrong = piece_limits(piece, world.robot())) return *wrong;
    if (!piece_exactly_free(world, piece)) return "the piece from " + pose_text(piece.start) + " collides";
    at = piece.end();
  }

  for (const Waypoint& w : path.waypoints) {
    if (!finite(w.pose) || !std::isfinite(w.s) || !std::isfinite(w.steer)) return "a waypoint is not finite";
    if (!exactly_free(world, w.pose))
      return "the waypoint at s = " + std::to_string(w.s) + " m " + pose_text(w.pose) + " collides";
  }
  const Waypoint& last = path.waypoints.back();
  if (!same_pose(last.pose, at)) return "the last waypoint is not where the pieces end";
  if (!goal.reached_by(last.pose))
    return "the path ends at " + pose_text(last.pose) + ", outside the goal " + pose_text(goal.pose);
  if (goal.mode && last.mode != *goal.mode) return "the path ends in the wrong mode";
  if (!std::isfinite(path.metrics.cost) || path.metrics.cost != path.metrics.cost_terms.total())
    return "the path's cost is not the sum of its terms";
  return std::nullopt;
}

}  // namespace quadsteer
