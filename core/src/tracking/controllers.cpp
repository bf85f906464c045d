#include "quadsteer/tracking/controllers.hpp"

#include <algorithm>
#include <cmath>

namespace quadsteer::tracking {

namespace {

using trajectory::TrajectorySample;

/// The reference position relative to the estimate, in a frame turned `frame` from the world's: (ahead, left).
Vec2 error_in_frame(const TrajectorySample& reference, const Pose& estimate, double frame) {
  double s, c;
  sin_cos(frame, s, c);
  const double dx = reference.pose.x - estimate.x, dy = reference.pose.y - estimate.y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

/// How far the counter-steer law may steer: (1 + steer_margin)·φmax, but never so far that the centre of rotation
/// comes within a quarter of the half track of the inner wheels, where their angle swings through 90° and their speed
/// through zero (in lateral mode, whose track is the wheelbase L, φmax itself is close to that).
double correction_steer_limit(const Robot& robot, const ControllerGains& gains, double wheelbase, double track) {
  const double icr_limit = portable::atan(wheelbase / (1.25 * track));  // R = wheelbase / (2 tan φ) ≥ 1.25 · track / 2
  const double wanted = std::min((1.0 + gains.steer_margin) * robot.params().max_steer, deg_to_rad(85.0));
  return std::max(robot.params().max_steer, std::min(wanted, icr_limit));
}

/// Kanayama, Kimura, Miyazaki and Noguchi (1990), "A stable tracking control method for an autonomous mobile robot",
/// with ω/v written as a curvature: κ = κ_r + k_y·e_y + d·k_θ·sin e_θ and v = v_r·cos e_θ + k_x·e_x, in the frame of
/// the mode's forward axis (ackermann: the heading; lateral: the body's right side, the track as wheelbase). The sign d
/// of the direction makes the law the forward one for a robot facing backwards when it reverses.
WheelStates counter_steer_command(const Robot& robot, const ControllerGains& gains, const TrajectorySample& reference,
                                  const Pose& estimate) {
  const bool lateral = reference.mode == Mode::lateral;
  const double wheelbase = lateral ? robot.params().track : robot.params().wheelbase;
  const Vec2 e = error_in_frame(reference, estimate, estimate.theta - (lateral ? kPi / 2 : 0.0));
  const double heading_error = angle_difference(reference.pose.theta, estimate.theta);
  const double direction = reference.direction < 0 ? -1.0 : 1.0;
  const double reference_curvature = 2.0 * portable::tan(reference.steer) / wheelbase;
  const double curvature =
      reference_curvature + gains.lateral * e.y() + direction * gains.heading * portable::sin(heading_error);
  const double speed = reference.speed * portable::cos(heading_error) + gains.along * e.x();
  const double max_steer = correction_steer_limit(robot, gains, wheelbase, lateral ? robot.params().wheelbase
                                                                                  : robot.params().track);
  const double steer = std::clamp(portable::atan(0.5 * curvature * wheelbase), -max_steer, max_steer);
  return robot.inverse_kinematics(reference.mode, speed, steer);
}

/// Parallel: the reference velocity fed forward plus proportional feedback on the position error along and across
/// the reference's course (the cross-track part faded in over the first fade_speed of the reference speed, so that at
/// departure the wheels point where the reference's do), and yaw feedback holding the heading.
BodyTwist parallel_twist(const ControllerGains& gains, const TrajectorySample& reference, const Pose& estimate) {
  const double course = estimate.theta + reference.steer;
  const Vec2 e = error_in_frame(reference, estimate, course);
  const double fade = std::min(1.0, std::abs(reference.speed) / gains.fade_speed);
  const double ahead = reference.speed + gains.along * e.x(), across = fade * gains.cross * e.y();
  double s, c;
  sin_cos(reference.steer, s, c);  // the course relative to the body
  const double heading_error = angle_difference(reference.pose.theta, estimate.theta);
  return {c * ahead - s * across, s * ahead + c * across, fade * gains.yaw * heading_error};
}

/// Spin: the reference yaw rate fed forward plus proportional heading feedback, and a position hold faded in with
/// the spin (none at rest, where it would swing the wheels off the spin angles).
BodyTwist spin_twist(const ControllerGains& gains, const TrajectorySample& reference, const Pose& estimate) {
  const double yaw_rate = reference.twist.omega;
  const double fade = std::min(1.0, std::abs(yaw_rate) / gains.fade_yaw_rate);
  const Vec2 e = error_in_frame(reference, estimate, estimate.theta);
  const double heading_error = angle_difference(reference.pose.theta, estimate.theta);
  return {fade * gains.cross * e.x(), fade * gains.cross * e.y(), yaw_rate + gains.yaw * heading_error};
}

/// The reference with its speed (spin: its yaw rate) the mean over the coming step: half a step of its acceleration
/// added in the direction it is changing. The trajectory's acceleration is d|v|/dt (spin: of the wheels' rim).
TrajectorySample over_the_step(const Robot& robot, const TrajectorySample& reference, double step) {
  TrajectorySample out = reference;
  const double change = 0.5 * step * reference.acceleration;
  if (reference.mode == Mode::spin) {
    const double sign = reference.twist.omega < 0 ? -1.0 : reference.twist.omega > 0 ? 1.0 : 0.0;
    out.twist.omega += sign * change / robot.wheel_circle_radius();
  } else {
    out.speed += (reference.direction < 0 ? -1.0 : 1.0) * change;
  }
  return out;
}

std::array<double, 4> reference_angles(const TrajectorySample& reference) {
  std::array<double, 4> out{};
  for (int i = 0; i < 4; ++i) out[i] = reference.wheels[i].angle;
  return out;
}

/// The worst wheel's angle from its command, modulo π [rad].
double misalignment(const WheelCommand& command, const RobotEstimate& estimate);

/// The wheel speeds' scale for the worst wheel's misalignment: 1 up to slow_misalignment, 0 from stop_misalignment.
double misalignment(const WheelCommand& command, const RobotEstimate& estimate) {
  double worst = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double off = std::abs(angle_difference(command[i].angle, estimate.wheel_angles[i]));
    worst = std::max(worst, std::min(off, kPi - off));
  }
  return worst;
}

double speed_scale(const ControllerGains& gains, const WheelCommand& command, const RobotEstimate& estimate) {
  const double worst = misalignment(command, estimate);
  const double span = gains.stop_misalignment - gains.slow_misalignment;
  return std::clamp(1.0 - (worst - gains.slow_misalignment) / span, 0.0, 1.0);
}

/// Each wheel's angle modulo π nearest the reference's wheel (the trajectory turns a wheel half round where that is
/// shorter, and chooses consistently; the actuator's own angle would flip the choice back and forth near a quarter
/// turn), led by `lag` × the reference wheel's rate.
void settle_on_actuators(WheelCommand& command, const TrajectorySample& reference, const RobotEstimate& estimate,
                         double lag, double steer_feedback) {
  for (int i = 0; i < 4; ++i) {
    nearest_equivalent(reference.wheels[i].angle, command[i].angle, command[i].speed);
    // Beyond a tenth of a radian the actuator turns at its rate limit anyway: the feedback is for the last bit.
    const double behind = std::clamp(angle_difference(command[i].angle, estimate.wheel_angles[i]), -0.1, 0.1);
    const double lead = lag * reference.wheels[i].rate;
    // The lead cancels the lag the controller models; the feedback on how far the wheel stands from its target
    // divides by 1 + steer_feedback what a lag slower or faster than the model leaves behind on a ramp.
    command[i].angle = normalize_angle(command[i].angle + lead + steer_feedback * behind);
  }
}

}  // namespace

void nearest_equivalent(double near, double& angle, double& speed) {
  if (std::abs(angle_difference(angle, near)) <= kPi / 2) return;
  angle = normalize_angle(angle + kPi);
  speed = -speed;
}

WheelCommand twist_command(const Robot& robot, const BodyTwist& twist, const std::array<double, 4>& near,
                           const std::array<double, 4>& fallback) {
  WheelCommand out{};
  for (int i = 0; i < 4; ++i) {
    const Vec2 p = robot.wheel_position(i);
    const double vx = twist.vx - twist.omega * p.y(), vy = twist.vy + twist.omega * p.x();
    const double speed = portable::hypot(vx, vy);
    if (speed < 1e-9) {
      out[i] = {fallback[i], 0.0};
      continue;
    }
    out[i] = {portable::atan2(vy, vx), speed};
    nearest_equivalent(near[i], out[i].angle, out[i].speed);
  }
  return out;
}

WheelCommand drive_command(const Robot& robot, const ControllerGains& gains, const TrajectorySample& reference,
                           const RobotEstimate& estimate, double lag, double step, bool departing) {
  const TrajectorySample ahead = over_the_step(robot, reference, step);
  WheelCommand command{};
  switch (reference.mode) {
    case Mode::ackermann:
    case Mode::lateral: command = counter_steer_command(robot, gains, ahead, estimate.pose); break;
    case Mode::parallel:
      command = twist_command(robot, parallel_twist(gains, ahead, estimate.pose), reference_angles(reference),
                              reference_angles(reference));
      break;
    case Mode::spin:
      command = twist_command(robot, spin_twist(gains, ahead, estimate.pose), reference_angles(reference),
                              reference_angles(reference));
      break;
  }
  for (int i = 0; i < 4; ++i) nearest_equivalent(reference.wheels[i].angle, command[i].angle, command[i].speed);
  // Depart only with every wheel where the command wants it: a wheel still turning would drag the body sideways.
  const double scale = departing && misalignment(command, estimate) > gains.depart_tolerance
                           ? 0.0
                           : speed_scale(gains, command, estimate);
  for (WheelState& w : command) w.speed *= scale;
  settle_on_actuators(command, reference, estimate, lag, gains.steer_feedback);
  return command;
}

WheelCommand rest_command(const ControllerGains& gains, const TrajectorySample& reference, const RobotEstimate& estimate,
                          double lag) {
  WheelCommand command{};
  for (int i = 0; i < 4; ++i) command[i] = {reference.wheels[i].angle, 0.0};
  settle_on_actuators(command, reference, estimate, lag, gains.steer_feedback);
  return command;
}

}  // namespace quadsteer::tracking
