#include "quadsteer/tools/independent_check.hpp"

#include <algorithm>
#include <cmath>

#include "quadsteer/world/obstacle.hpp"

namespace quadsteer::tools {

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

/// Whether a sample lies on an interval the smoother made (not on one of the planner's own pieces, nor at rest).
bool on_smoothed_stretch(const trajectory::Trajectory& t, const Robot& robot, const trajectory::TrajectorySample& x) {
  const trajectory::DriveSegment& d = t.segments[static_cast<std::size_t>(x.segment)].drive;
  if (!d.translates() || x.phase != trajectory::Phase::drive) return false;
  const trajectory::CurvatureCurve& c = d.curve;
  (void)robot;
  const double s = x.s - t.segments[static_cast<std::size_t>(x.segment)].distance_before;
  return !c.intervals()[static_cast<std::size_t>(c.interval_at(s))].raw;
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

std::string independent_trajectory_check(const Scenario& s, const Path& path, const trajectory::Trajectory& t) {
  using trajectory::TrajectorySample;
  const std::vector<TrajectorySample>& x = t.samples;
  if (x.empty()) return "trajectory without samples";
  const Pose& end = path.waypoints.back().pose;
  if (x.front().t != 0.0 || std::hypot(x.front().pose.x - path.start.x, x.front().pose.y - path.start.y) > 1e-9)
    return "trajectory does not start at the start at t = 0";
  if (std::hypot(x.back().pose.x - end.x, x.back().pose.y - end.y) > 1e-6 ||
      std::abs(angle_difference(x.back().pose.theta, end.theta)) > 1e-6)
    return "trajectory does not end where the path ends";
  if (x.back().t != t.metrics.execution_time) return "the last sample is not at the execution time";
  const Robot robot(s.robot);
  const double v_max = t.limits.v_max * (1 + 1e-9), a_max = t.limits.a_max * (1 + 1e-9) + 1e-9;
  const double rate = t.limits.steer_rate * (1 + 1e-9) + 1e-9;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::string at = "trajectory sample " + std::to_string(i);
    if (!std::isfinite(x[i].t) || !std::isfinite(x[i].pose.x) || !std::isfinite(x[i].pose.y) || !std::isfinite(x[i].speed))
      return at + " is not finite";
    if (std::abs(x[i].speed) > v_max) return at + " exceeds v_max";
    if (!exactly_free(s, x[i].pose) && on_smoothed_stretch(t, robot, x[i])) return at + " collides";
    if (i == 0) continue;
    const double dt = x[i].t - x[i - 1].t;
    if (!(dt > 0)) return at + ": time does not increase";
    if (std::abs(std::abs(x[i].speed) - std::abs(x[i - 1].speed)) / dt > a_max) return at + " exceeds a_max";
    // Samples nanoseconds apart (both ends of a tiny dwell) carry the rounding of their times: 1e-12 rad of slack.
    for (int w = 0; w < 4; ++w)
      if (std::abs(trajectory::wheel_turn(x[i - 1].wheels[w].angle, x[i].wheels[w].angle)) / dt > rate + 1e-12 / dt)
        return at + ": wheel " + std::to_string(w) + " turns faster than max_steer_rate";
  }
  for (std::size_t i = 0; i < t.segments.size(); ++i) {
    const trajectory::TrajectorySegment& seg = t.segments[i];
    for (const double when : {seg.start_time, seg.depart_time(), seg.end_time}) {
      // Boundaries closer than a nanosecond share one sample (a dwell of a wheel turn below 1e-8 rad).
      const auto sample =
          std::find_if(x.begin(), x.end(), [&](const TrajectorySample& y) { return std::abs(y.t - when) <= 1e-9; });
      if (sample == x.end() || sample->speed != 0.0) return "trajectory segment " + std::to_string(i) + " not at rest at its ends";
    }
    // What the smoother made, every centimetre; the planner's own pieces are its path, checked at its waypoints
    // by independent_check.
    if (!seg.drive.translates()) continue;
    const trajectory::CurvatureCurve& c = seg.drive.curve;
    for (int j = 0; j < c.interval_count(); ++j) {
      const trajectory::CurveInterval& in = c.intervals()[static_cast<std::size_t>(j)];
      if (in.raw) continue;
      const int n = saturating_int(std::ceil(in.length / 0.01), 1, 10'000'000);
      for (int k = 0; k <= n; ++k) {
        const double at = c.knot(j) + in.length * k / n;
        if (!exactly_free(s, trajectory::pose_at(seg.drive, robot, at, j)))
          return "trajectory segment " + std::to_string(i) + " (smoothed) collides at " + std::to_string(at) + " m";
      }
    }
  }
  if (t.metrics.execution_time > t.metrics.raw_execution_time) return "the trajectory is slower than the raw path";
  return "";
}

}  // namespace quadsteer::tools
