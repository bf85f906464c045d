#include "quadsteer/tools/independent_check.hpp"

#include <algorithm>
#include <cmath>

#include "quadsteer/world/obstacle.hpp"

namespace quadsteer::tools {

namespace {

/// The scenario's exact obstacle shapes and raster cells, with bounding boxes to skip the far ones.
class ExactWorld {
 public:
  explicit ExactWorld(const Scenario& s) : s_(s) {
    for (const Obstacle& o : s.map.obstacles) boxes_.push_back(bounding_box(o));
  }

  /// The robot rectangle at `p` lies inside the map and touches no obstacle's exact shape nor any raster cell.
  bool is_free(const Pose& p) const {
    const OrientedRect rect{{p.x, p.y}, p.theta, s_.robot.length / 2, s_.robot.width / 2};
    const double x0 = s_.map.origin.x(), y0 = s_.map.origin.y();
    AlignedBox box{1e300, 1e300, -1e300, -1e300};
    for (const Vec2& c : rect.corners()) {
      if (!(c.x() >= x0 && c.x() <= x0 + s_.map.width && c.y() >= y0 && c.y() <= y0 + s_.map.height)) return false;
      box = {std::min(box.x_min, c.x()), std::min(box.y_min, c.y()), std::max(box.x_max, c.x()), std::max(box.y_max, c.y())};
    }
    for (std::size_t i = 0; i < boxes_.size(); ++i) {
      const AlignedBox& b = boxes_[i];
      if (b.x_max < box.x_min || b.x_min > box.x_max || b.y_max < box.y_min || b.y_min > box.y_max) continue;
      if (intersects(rect, s_.map.obstacles[i])) return false;
    }
    if (s_.map.raster.empty()) return true;
    const double res = s_.map.resolution;
    const int c0 = std::max(0, static_cast<int>(std::floor((box.x_min - x0) / res)));
    const int c1 = std::min(s_.map.raster_cols - 1, static_cast<int>(std::floor((box.x_max - x0) / res)));
    const int r0 = std::max(0, static_cast<int>(std::floor((box.y_min - y0) / res)));
    const int r1 = std::min(s_.map.raster_rows - 1, static_cast<int>(std::floor((box.y_max - y0) / res)));
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c)
        if (s_.map.raster[static_cast<std::size_t>(r) * s_.map.raster_cols + c] &&
            intersects(rect, AlignedBox{x0 + c * res, y0 + r * res, x0 + (c + 1) * res, y0 + (r + 1) * res}))
          return false;
    return true;
  }

 private:
  const Scenario& s_;
  std::vector<AlignedBox> boxes_;
};

/// The motion between two consecutive waypoints, rebuilt from the two alone: in spin the centre stays and the
/// heading turns evenly; otherwise the centre follows the circular arc (or line) from a to b whose course turns by
/// `turn` — the heading's change in the steered modes, twice the angle between a's course and the chord in parallel —
/// and the heading turns evenly with it. The arc is what every mode drives at a constant input; a waypoint shows the
/// input from it on (make_path), so the motion to b is driven in a's mode at a's input.
class WaypointInterval {
 public:
  WaypointInterval(const Waypoint& a, const Waypoint& b) : a_(a), heading_change_(angle_difference(b.pose.theta, a.pose.theta)) {
    const double dx = b.pose.x - a.pose.x, dy = b.pose.y - a.pose.y;
    chord_ = std::hypot(dx, dy);
    chord_direction_ = std::atan2(dy, dx);
    if (a.mode == Mode::parallel) turn_ = 2.0 * angle_difference(chord_direction_, a.pose.theta + a.steer);
    else if (a.mode != Mode::spin) turn_ = heading_change_;
  }

  /// The length of travel of the footprint point that moves farthest (bounded by the circumscribed radius).
  double travel(double circumscribed_radius) const {
    const double arc = std::abs(turn_) < 1e-9 ? chord_ : chord_ * (0.5 * turn_) / std::sin(0.5 * turn_);
    return std::abs(arc) + std::abs(heading_change_) * circumscribed_radius;
  }
  double chord() const { return chord_; }
  double chord_direction() const { return chord_direction_; }
  /// The centre's direction of travel at a.
  double course_at_start() const { return chord_direction_ - 0.5 * turn_; }

  /// The pose at fraction t ∈ [0, 1].
  Pose at(double t) const {
    Pose p = a_.pose;
    p.theta = a_.pose.theta + t * heading_change_;
    if (chord_ == 0.0) return p;
    const double sub = std::abs(turn_) < 1e-9 ? t * chord_ : chord_ * std::sin(0.5 * t * turn_) / std::sin(0.5 * turn_);
    const double direction = chord_direction_ - 0.5 * turn_ + 0.5 * t * turn_;
    p.x += sub * std::cos(direction);
    p.y += sub * std::sin(direction);
    return p;
  }

 private:
  const Waypoint& a_;
  double heading_change_;
  double chord_ = 0.0, chord_direction_ = 0.0, turn_ = 0.0;
};

/// What is wrong with the motion from waypoint i − 1 to i: it must be one a 4WIS robot drives in a's mode (spin
/// does not move the centre; in the steered modes the centre moves along the body axis of the mode, in
/// parallel along the waypoint's steer direction), and no pose along it, every millimetre of the farthest-moving
/// footprint point's travel, may touch an obstacle.
std::string interval_problem(const Scenario& s, const ExactWorld& exact, const std::vector<Waypoint>& w, std::size_t i) {
  const Waypoint &a = w[i - 1], &b = w[i];
  const std::string at = "between waypoints " + std::to_string(i - 1) + " and " + std::to_string(i);
  const WaypointInterval motion(a, b);
  if (a.mode != b.mode) {  // a switch happens in place
    if (motion.chord() > 1e-9 || std::abs(angle_difference(a.pose.theta, b.pose.theta)) > 1e-9)
      return at + ": the mode changes while the robot moves";
    return "";
  }
  if (a.mode == Mode::spin && motion.chord() > 1e-9) return at + ": a spin moves the centre";
  if (a.mode != Mode::spin && motion.chord() > 1e-6) {
    // The course at a, against the axis the mode drives along (ackermann along the heading, lateral across it,
    // parallel in the waypoint's direction): a steered robot does not slide sideways.
    double axis = a.pose.theta;
    if (a.mode == Mode::lateral) axis += kPi / 2;
    const double off = std::abs(angle_difference(motion.course_at_start(), axis));
    // Parallel's course may bend along an arc, by at most make_path's 0.05 rad between waypoints.
    const double slip = a.mode == Mode::parallel ? std::max(0.0, std::abs(2.0 * angle_difference(motion.course_at_start(),
                                                                                   motion.chord_direction())) - 0.05)
                                                 : std::min(off, kPi - off);
    if (slip > 1e-6) return at + ": the robot slides sideways (" + std::to_string(slip) + " rad off its axis)";
  }
  const double circumscribed = 0.5 * std::hypot(s.robot.length, s.robot.width);
  const int n = saturating_int(std::ceil(motion.travel(circumscribed) / 1e-3), 1, 10'000'000);
  for (int k = 1; k < n; ++k)
    if (!exact.is_free(motion.at(static_cast<double>(k) / n))) return at + ": collides " + std::to_string(k) + " mm along";
  return "";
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
  const ExactWorld exact(s);
  for (std::size_t i = 0; i < path.waypoints.size(); ++i) {
    const Waypoint& w = path.waypoints[i];
    if (!exact.is_free(w.pose)) return "waypoint " + std::to_string(i) + " collides";
    if (i == 0) continue;
    if (!(w.s - path.waypoints[i - 1].s <= 0.05 + 1e-9 && w.s >= path.waypoints[i - 1].s))
      return "waypoint " + std::to_string(i) + " jumps";
    const std::string between = interval_problem(s, exact, path.waypoints, i);
    if (!between.empty()) return between;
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
  const ExactWorld exact(s);
  const double v_max = t.limits.v_max * (1 + 1e-9), a_max = t.limits.a_max * (1 + 1e-9) + 1e-9;
  const double rate = t.limits.steer_rate * (1 + 1e-9) + 1e-9;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::string at = "trajectory sample " + std::to_string(i);
    if (!std::isfinite(x[i].t) || !std::isfinite(x[i].pose.x) || !std::isfinite(x[i].pose.y) || !std::isfinite(x[i].speed))
      return at + " is not finite";
    if (std::abs(x[i].speed) > v_max) return at + " exceeds v_max";
    if (!exact.is_free(x[i].pose) && on_smoothed_stretch(t, robot, x[i])) return at + " collides";
    if (i == 0) continue;
    const double dt = x[i].t - x[i - 1].t;
    if (!(dt > 0)) return at + ": time does not increase";
    if (std::abs(std::abs(x[i].speed) - std::abs(x[i - 1].speed)) / dt > a_max) return at + " exceeds a_max";
    // Samples nanoseconds apart (both ends of a tiny dwell) carry the rounding of their times: 1e-12 rad of slack.
    for (int w = 0; w < 4; ++w)
      if (std::abs(quadsteer::wheel_turn(x[i - 1].wheels[w].angle, x[i].wheels[w].angle)) / dt > rate + 1e-12 / dt)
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
        if (!exact.is_free(trajectory::pose_at(seg.drive, robot, at, j)))
          return "trajectory segment " + std::to_string(i) + " (smoothed) collides at " + std::to_string(at) + " m";
      }
    }
  }
  if (t.metrics.execution_time > t.metrics.raw_execution_time) return "the trajectory is slower than the raw path";
  return "";
}

}  // namespace quadsteer::tools
