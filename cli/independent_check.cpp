#include "independent_check.hpp"

#include <cmath>

#include "quadsteer/obstacle.hpp"

namespace quadsteer::cli {

namespace {

/// The robot rectangle at `p` lies inside the map and touches no obstacle's exact shape.
bool exactly_free(const Scenario& s, const Pose& p) {
  const OrientedRect rect{{p.x, p.y}, p.theta, s.robot.length / 2, s.robot.width / 2};
  const double x0 = s.map.origin.x(), y0 = s.map.origin.y();
  for (const Vec2& c : rect.corners())
    if (c.x() < x0 || c.x() > x0 + s.map.width || c.y() < y0 || c.y() > y0 + s.map.height) return false;
  for (const Obstacle& o : s.map.obstacles)
    if (intersects(rect, o)) return false;
  return true;
}

}  // namespace

std::string independent_check(const Scenario& s, const Path& path) {
  if (path.waypoints.empty()) return "no waypoints";
  const Pose& first = path.waypoints.front().pose;
  const Pose& last = path.waypoints.back().pose;
  const bool starts_in_goal = std::hypot(s.start.x - s.goal.x, s.start.y - s.goal.y) <= s.goal_tolerance.xy + 1e-6 &&
                              (s.goal_tolerance.any_heading ||
                               std::abs(angle_difference(s.start.theta, s.goal.theta)) <= s.goal_tolerance.heading + 1e-6);
  if (path.waypoints.size() < 2 && !starts_in_goal) return "fewer than two waypoints";
  if (std::hypot(first.x - s.start.x, first.y - s.start.y) > 1e-9 ||
      std::abs(angle_difference(first.theta, s.start.theta)) > 1e-9)
    return "does not start at the start";
  if (std::hypot(last.x - s.goal.x, last.y - s.goal.y) > s.goal_tolerance.xy + 1e-6) return "ends away from the goal";
  if (!s.goal_tolerance.any_heading &&
      std::abs(angle_difference(last.theta, s.goal.theta)) > s.goal_tolerance.heading + 1e-6)
    return "ends off the goal heading by " + std::to_string(std::abs(angle_difference(last.theta, s.goal.theta))) + " rad";
  if (s.goal_mode && path.waypoints.back().mode != *s.goal_mode) return "ends in another mode than goal.mode";
  for (std::size_t i = 0; i < path.waypoints.size(); ++i) {
    const Waypoint& w = path.waypoints[i];
    if (!exactly_free(s, w.pose)) return "waypoint " + std::to_string(i) + " collides";
    if (i > 0 && !(w.s - path.waypoints[i - 1].s <= 0.05 + 1e-9 && w.s >= path.waypoints[i - 1].s))
      return "waypoint " + std::to_string(i) + " jumps";
  }
  if (path.metrics.cost != path.metrics.cost_terms.total()) return "cost is not the sum of its terms";
  return "";
}

}  // namespace quadsteer::cli
