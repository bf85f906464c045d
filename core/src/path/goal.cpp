#include "quadsteer/path/goal.hpp"

#include <algorithm>
#include <cmath>

namespace quadsteer {

double Goal::position_residual(const Pose& p) const {
  return std::max(0.0, portable::hypot(p.x - pose.x, p.y - pose.y) - tolerance.xy);
}

double Goal::heading_residual(double theta) const {
  if (tolerance.any_heading) return 0.0;
  return std::max(0.0, std::abs(angle_difference(pose.theta, theta)) - tolerance.heading);
}

bool Goal::reached_by(const Pose& p) const {
  return position_residual(p) <= kGoalPositionSlack && heading_residual(p.theta) <= kGoalHeadingSlack;
}

int goal_targets(const Goal& goal, const Pose& from, std::array<Pose, 3>& out) {
  const double x = goal.pose.x, y = goal.pose.y;
  if (goal.tolerance.any_heading) {
    const double bearing = portable::atan2(y - from.y, x - from.x);
    out = {Pose{x, y, from.theta}, Pose{x, y, bearing}, Pose{x, y, normalize_angle(bearing + kPi)}};
    return 3;
  }
  out[0] = goal.pose;
  const double off = angle_difference(from.theta, goal.pose.theta);
  const double clamped = std::clamp(off, -goal.tolerance.heading, goal.tolerance.heading);
  if (clamped == 0.0) return 1;
  out[1] = {x, y, normalize_angle(goal.pose.theta + clamped)};
  return 2;
}

}  // namespace quadsteer
