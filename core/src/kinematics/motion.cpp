#include "quadsteer/kinematics/motion.hpp"

#include <cmath>

namespace quadsteer {

namespace {

/// The angle between the heading and the mode's effective forward axis.
double forward_axis_offset(Mode mode) { return mode == Mode::lateral ? -kPi / 2 : 0.0; }

double wheelbase_of(const Robot& robot, Mode mode) {
  return mode == Mode::lateral ? robot.params().track : robot.params().wheelbase;
}

}  // namespace

MotionPiece MotionPiece::steered(const Robot& robot, Mode mode, const Pose& start, int direction, double steer,
                                 double length) {
  const double curvature = 2.0 * portable::tan(steer) / wheelbase_of(robot, mode);
  MotionPiece p = with_curvature(robot, mode, start, direction, curvature, length);
  p.motion.steer = steer;  // exact input, not re-derived through atan
  return p;
}

MotionPiece MotionPiece::with_curvature(const Robot& robot, Mode mode, const Pose& start, int direction,
                                        double curvature, double length) {
  MotionPiece p;
  p.motion = {mode, direction, portable::atan(0.5 * curvature * wheelbase_of(robot, mode)), length};
  p.start = start;
  p.course = normalize_angle(start.theta + forward_axis_offset(mode) + (direction < 0 ? kPi : 0.0));
  // Driving backwards along a left-turning arc turns the heading clockwise.
  p.yaw_rate = direction * curvature;
  p.course_rate = p.yaw_rate;
  return p;
}

MotionPiece MotionPiece::parallel(const Pose& start, double direction_rel, double course_rate, double length) {
  MotionPiece p;
  p.motion = {Mode::parallel, 1, normalize_angle(direction_rel + course_rate * length), length};
  p.start = start;
  p.course = normalize_angle(start.theta + direction_rel);
  p.course_rate = course_rate;
  p.yaw_rate = 0.0;
  return p;
}

MotionPiece MotionPiece::spin(const Robot& robot, const Pose& start, double yaw) {
  MotionPiece p;
  const double r = robot.wheel_circle_radius();
  p.motion = {Mode::spin, 1, 0.0, std::abs(yaw) * r};
  p.start = start;
  p.course = start.theta;
  p.yaw_rate = (yaw >= 0 ? 1.0 : -1.0) / r;
  p.course_rate = 0.0;
  p.translates = false;
  return p;
}

Pose MotionPiece::pose_at(double s) const {
  Pose q = start;
  q.theta = normalize_angle(start.theta + yaw_rate * s);
  if (!translates) return q;
  const double turn = course_rate * s;
  if (!(std::abs(turn) >= 1e-9)) {  // a NaN turn (an infinite s) too: no division by a zero rate
    // Second-order expansion of the arc: exact to rounding for tiny turns, no 0/0.
    const double c = course + 0.5 * turn;
    q.x += s * portable::cos(c);
    q.y += s * portable::sin(c);
  } else {
    q.x += (portable::sin(course + turn) - portable::sin(course)) / course_rate;
    q.y += (portable::cos(course) - portable::cos(course + turn)) / course_rate;
  }
  return q;
}

double MotionPiece::relative_course_at(double s) const {
  if (motion.mode != Mode::parallel) return motion.steer;
  return normalize_angle(course + course_rate * s - start.theta);
}

}  // namespace quadsteer
