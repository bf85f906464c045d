#include "quadsteer/trajectory/drive_segment.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <variant>

namespace quadsteer::trajectory {

namespace {

double wheelbase_of(const Robot& robot, Mode mode) {
  return mode == Mode::lateral ? robot.params().track : robot.params().wheelbase;
}

/// Collects the pieces of one segment and their raw curve intervals.
class SegmentBuilder {
 public:
  SegmentBuilder(const MotionPiece& first, int switches_before)
      : start_course_(first.course), end_course_(first.course) {
    segment_.mode = first.motion.mode;
    segment_.direction = first.motion.mode == Mode::spin ? 1 : first.motion.direction;
    segment_.switches_before = switches_before;
    segment_.start_pose = first.start;
    segment_.heading_offset = angle_difference(first.course, first.start.theta);
    add(first);
  }

  /// Whether `piece` drives on without a stop: same mode and direction, the same turning sense in spin, and in
  /// parallel a travel direction within 90° of the current one.
  bool continues_with(const MotionPiece& piece) const {
    if (piece.motion.mode != segment_.mode) return false;
    switch (segment_.mode) {
      case Mode::ackermann:
      case Mode::lateral: return piece.motion.direction == segment_.direction;
      case Mode::parallel: return std::abs(angle_difference(piece.course, end_course_)) <= kPi / 2;
      case Mode::spin: return (piece.yaw_rate >= 0) == (segment_.yaw >= 0);
    }
    return false;
  }

  void add(const MotionPiece& piece) {
    segment_.end_pose = piece.end();
    if (!piece.translates) {
      segment_.yaw += piece.yaw_rate * piece.length();
      return;
    }
    const double jump = intervals_.empty() ? 0.0 : angle_difference(piece.course, end_course_);
    intervals_.push_back({piece.length(), piece.course_rate, piece.course_rate, jump, true});
    end_course_ += jump + piece.course_rate * piece.length();
  }

  DriveSegment finish() {
    if (segment_.translates())
      segment_.curve = CurvatureCurve(segment_.start_pose.position(), start_course_, std::move(intervals_));
    return std::move(segment_);
  }

 private:
  DriveSegment segment_;
  std::vector<CurveInterval> intervals_;
  double start_course_;
  double end_course_;  ///< unwrapped
};

}  // namespace

double DriveSegment::length(const Robot& robot) const {
  return translates() ? curve.length() : std::abs(yaw) * robot.wheel_circle_radius();
}

SegmentedPath split_into_segments(const Path& path) {
  SegmentedPath out;
  out.start_mode = path.start_mode;
  out.end_mode = path.start_mode;
  out.end_pose = path.waypoints.empty() ? path.start : path.waypoints.back().pose;
  std::optional<SegmentBuilder> current;
  int pending_switches = 0;
  const auto close = [&] {
    if (current) out.segments.push_back(current->finish());
    current.reset();
  };
  for (const PathElement& element : path.elements) {
    if (const auto* sw = std::get_if<ModeSwitch>(&element)) {
      close();
      ++pending_switches;
      out.end_mode = sw->to;
      continue;
    }
    const MotionPiece& piece = std::get<MotionPiece>(element);
    if (!(piece.length() > 0)) continue;  // a zero-length piece moves nothing
    if (current && current->continues_with(piece)) {
      current->add(piece);
      continue;
    }
    close();
    current.emplace(piece, pending_switches);
    pending_switches = 0;
  }
  close();
  out.final_switches = pending_switches;
  return out;
}

double steer_at(const DriveSegment& segment, const Robot& robot, double s, int interval) {
  switch (segment.mode) {
    case Mode::ackermann:
    case Mode::lateral:
      return portable::atan(0.5 * segment.direction * segment.curve.curvature(s, interval) *
                       wheelbase_of(robot, segment.mode));
    case Mode::parallel: return normalize_angle(segment.curve.course(s, interval) - segment.start_pose.theta);
    case Mode::spin: return 0.0;
  }
  return 0.0;
}

Pose pose_at(const DriveSegment& segment, const Robot& robot, double s, int interval) {
  if (!segment.translates()) {
    const double r = robot.wheel_circle_radius();
    Pose p = segment.start_pose;
    p.theta = normalize_angle(p.theta + (segment.yaw >= 0 ? 1.0 : -1.0) * s / r);
    return p;
  }
  const Vec2 position = segment.curve.position(s, interval);
  const double theta = segment.mode == Mode::parallel
                           ? segment.start_pose.theta
                           : normalize_angle(segment.curve.course(s, interval) - segment.heading_offset);
  return {position.x(), position.y(), theta};
}

Pose pose_at(const DriveSegment& segment, const Robot& robot, double s) {
  return pose_at(segment, robot, s, segment.translates() ? segment.curve.interval_at(s) : 0);
}

double commanded_speed(const DriveSegment& segment, double speed) {
  if (segment.mode == Mode::spin) return segment.yaw >= 0 ? speed : -speed;
  return segment.direction * speed;
}

WheelStates wheels_at(const DriveSegment& segment, const Robot& robot, double s, int interval, double speed) {
  const double steer = segment.translates() ? steer_at(segment, robot, s, interval) : 0.0;
  return robot.inverse_kinematics(segment.mode, commanded_speed(segment, speed), steer);
}

namespace {

/// The virtual vehicle of ackermann and lateral: its wheelbase B, its track T, and t = tan φ at curvature k.
struct CounterSteer {
  double base, track, t_per_curvature;
};

CounterSteer counter_steer_of(const DriveSegment& segment, const Robot& robot) {
  const double b = wheelbase_of(robot, segment.mode);
  const double other = segment.mode == Mode::lateral ? robot.params().wheelbase : robot.params().track;
  return {b, other, 0.5 * segment.direction * b};
}

/// d(angle)/dt for the wheel on the inner (−T) or outer (+T) side: B² / ((B·t)² + (B ∓ T·t)²).
double angle_per_tan(const CounterSteer& v, double t, double side) {
  const double x = v.base + side * v.track * t, y = v.base * t;
  return v.base * v.base / (x * x + y * y);
}

}  // namespace

std::array<double, 4> wheel_angle_slopes(const DriveSegment& segment, const Robot& robot, double s, int interval) {
  if (!segment.translates()) return {};
  const CurveInterval& in = segment.curve.intervals()[static_cast<std::size_t>(interval)];
  if (segment.mode == Mode::parallel) {
    const double k = segment.curve.curvature(s, interval);
    return {k, k, k, k};
  }
  const CounterSteer v = counter_steer_of(segment, robot);
  const double dt_ds = v.t_per_curvature * (in.k1 - in.k0) / in.length;
  if (dt_ds == 0.0) return {};
  const double t = v.t_per_curvature * segment.curve.curvature(s, interval);
  const double left = angle_per_tan(v, t, -1.0) * dt_ds, right = angle_per_tan(v, t, 1.0) * dt_ds;
  // inverse_kinematics: ackermann FL = left, FR = right, rear mirrored; lateral FR = left, RR = right, the body's
  // left side mirrored.
  if (segment.mode == Mode::ackermann) return {left, right, -left, -right};
  return {-left, left, -right, right};
}

double max_wheel_angle_slope(const DriveSegment& segment, const Robot& robot, int interval) {
  if (!segment.translates()) return 0.0;
  const CurveInterval& in = segment.curve.intervals()[static_cast<std::size_t>(interval)];
  if (segment.mode == Mode::parallel) return std::max(std::abs(in.k0), std::abs(in.k1));
  const CounterSteer v = counter_steer_of(segment, robot);
  const double dt_ds = std::abs(v.t_per_curvature * (in.k1 - in.k0) / in.length);
  if (dt_ds == 0.0) return 0.0;
  // (B·u)² + (B − T·u)² over u = |t| in the interval's range is least at u* = B·T/(B² + T²), clamped to it.
  const double t0 = v.t_per_curvature * in.k0, t1 = v.t_per_curvature * in.k1;
  const double hi = std::max(std::abs(t0), std::abs(t1));
  const double lo = (t0 >= 0) == (t1 >= 0) ? std::min(std::abs(t0), std::abs(t1)) : 0.0;
  const double u = std::clamp(v.base * v.track / (v.base * v.base + v.track * v.track), lo, hi);
  return angle_per_tan(v, u, -1.0) * dt_ds;
}

}  // namespace quadsteer::trajectory
