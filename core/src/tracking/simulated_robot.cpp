#include "quadsteer/tracking/simulated_robot.hpp"

#include <algorithm>
#include <cmath>

namespace quadsteer::tracking {

SimulatedRobot::SimulatedRobot(const Robot& robot, const ActuatorLimits& limits, const Pose& start,
                               const std::array<double, 4>& wheel_angles, const std::array<double, 4>& steer_offsets,
                               double dt)
    : robot_(&robot), limits_(limits), pose_(start), offsets_(steer_offsets), dt_(dt) {
  for (int i = 0; i < 4; ++i) wheels_[i] = {wheel_angles[i], 0.0};
  // x' = (u − x)/τ discretised by the bilinear (Tustin) rule: exact enough at dt ≪ τ, and free of exp. τ = 0 is no lag.
  for (int i = 0; i < 4; ++i) {
    const double tau = limits.steer_time_constant[i];
    lag_gain_[i] = tau <= 0 ? 1.0 : std::min(1.0, dt / (tau + 0.5 * dt));
  }
}

void SimulatedRobot::step(const WheelCommand& command, const std::array<double, 4>& slip) {
  const double max_turn = limits_.steer_rate * dt_;
  const double max_speed_change = limits_.wheel_acceleration * dt_;
  WheelStates ground{};
  for (int i = 0; i < 4; ++i) {
    WheelState& w = wheels_[i];
    const double turn = std::clamp(lag_gain_[i] * angle_difference(command[i].angle, w.angle), -max_turn, max_turn);
    w.angle = normalize_angle(w.angle + turn);
    const double wanted = std::clamp(command[i].speed, -limits_.wheel_speed, limits_.wheel_speed);
    w.speed += std::clamp(wanted - w.speed, -max_speed_change, max_speed_change);
    ground[i] = {w.angle + offsets_[i], w.speed * (1.0 - slip[i])};
  }
  twist_ = robot_->forward_kinematics(ground);
  // The twist held over the step moves the centre along a circular arc: the mean heading over the step, and the
  // chord's length sin(ωdt/2)/(ω/2) in place of dt.
  const double half_turn = 0.5 * twist_.omega * dt_;
  const double chord = std::abs(half_turn) < 1e-9 ? dt_ : dt_ * portable::sin(half_turn) / half_turn;
  double s, c;
  sin_cos(pose_.theta + half_turn, s, c);
  pose_.x += chord * (c * twist_.vx - s * twist_.vy);
  pose_.y += chord * (s * twist_.vx + c * twist_.vy);
  pose_.theta = normalize_angle(pose_.theta + 2.0 * half_turn);
}

bool SimulatedRobot::at_rest(double speed) const {
  return std::all_of(wheels_.begin(), wheels_.end(), [&](const WheelState& w) { return std::abs(w.speed) < speed; });
}

}  // namespace quadsteer::tracking
