// One tracking controller per mode, each a published law (docs/tracking.md cites them), all tracking the trajectory
// in time (the reference is where the robot should be now, not the nearest point of the path):
//  - ackermann and lateral: Kanayama et al.'s law (1990) in curvature form, in the mode's frame (lateral: the body's
//    right side forward, the track W as wheelbase), realised by Robot::inverse_kinematics;
//  - parallel: velocity feed-forward with proportional position feedback at the held heading (the cross-track part
//    faded in with the reference speed), and a small yaw correction that holds the heading against wheel offsets;
//  - spin: yaw-rate feed-forward with proportional heading feedback, and a position hold faded in with the spin.
// The rigid-body wheel commands of a twist (each wheel's velocity v + ω × r_i) realise the last two.
// At rest (the reference dwelling at a switch or a stop) the wheels follow the reference's wheels and do not roll;
// the robot departs only once its wheels stand within depart_tolerance of the command, and while it drives it slows
// down when a wheel lags behind its command (a steering-aware speed governor).
#pragma once

#include <array>

#include "quadsteer/kinematics/robot.hpp"
#include "quadsteer/tracking/simulated_robot.hpp"
#include "quadsteer/trajectory/trajectory.hpp"

namespace quadsteer::tracking {

/// Gains (SI units; distances in metres). The defaults track Table I's robot at v_ref = 1 m/s.
struct ControllerGains {
  double along = 3.0;          ///< k_x: speed per metre of along-track error [1/s]
  double lateral = 25.0;       ///< k_y: curvature per metre of lateral error (ackermann, lateral) [1/m²]
  double heading = 10.0;       ///< k_θ: curvature per radian of heading error (ackermann, lateral) [1/m]
  double cross = 3.0;          ///< parallel: cross-track speed per metre of error [1/s]
  double yaw = 3.0;            ///< parallel and spin: yaw rate per radian of heading error [1/s]
  /// ackermann and lateral: the controller may steer up to (1 + steer_margin)·φmax (below 85°, and short of putting the
  /// centre of rotation within 1.25 half tracks of the centre, where the inner wheels' angles swing) to correct. The
  /// trajectory turns at up to φmax, so without a margin a robot that drifts to the outside of a full-lock turn has no
  /// steering left to come back; φmax is the planner's limit, a 4WIS robot's wheels turn much further.
  double steer_margin = 0.25;
  /// Each wheel's command adds this × how far the wheel stands from its target to the lead that cancels the modelled
  /// lag: what an actuator slower or faster than the model leaves behind on a ramp shrinks by 1 + steer_feedback. track()
  /// caps it at τ/dt − ½, below deadbeat for the modelled lag, where the sampled loop would overshoot.
  double steer_feedback = 2.0;
  double fade_speed = 0.2;     ///< parallel: the reference speed at which the cross-track feedback is whole [m/s]
  double fade_yaw_rate = 0.5;  ///< spin: the reference yaw rate at which the position hold is whole [rad/s]
  double depart_tolerance = 0.05;  ///< how far a wheel may stand from its command when the robot departs [rad]
  /// While driving, the wheel speeds are scaled down linearly from 1 at this misalignment (the worst wheel's angle from
  /// its command, modulo π) to 0 at stop_misalignment, so that a wheel that cannot keep up slows the robot until it has
  /// caught up rather than drag the body off the curve [rad].
  double slow_misalignment = 0.05;
  double stop_misalignment = 0.3;
};

/// The controller's view of the robot: its estimated pose and the wheel actuators' angles.
struct RobotEstimate {
  Pose pose;
  std::array<double, 4> wheel_angles{};
};

/// The wheel command tracking `reference` (the trajectory's state now) from `estimate`, for a robot whose steering
/// lags with time constant `lag`: the command leads by lag × the reference wheel's rate, which cancels a first-order
/// lag on a ramp, plus steer_feedback × the wheel's distance from its target (at most 0.1 rad of it). Each wheel's
/// angle is taken modulo π nearest the reference's wheel (the speed flips with it). The speed fed forward is the
/// reference's mean over the coming control step of `step` seconds (its speed now plus half a step of its
/// acceleration): the command is held over the step, and the reference's speed now would fall behind by a·step/2 on
/// every ramp. `departing`: the robot is at rest and does not roll (zero speeds) until every wheel stands within
/// depart_tolerance of its target; otherwise the speeds are scaled down by the worst wheel's misalignment.
WheelCommand drive_command(const Robot& robot, const ControllerGains& gains, const trajectory::TrajectorySample& reference,
                           const RobotEstimate& estimate, double lag, double step, bool departing);

/// The wheel command at rest: the reference's wheel angles (led by the lag as above), zero rim speed.
WheelCommand rest_command(const ControllerGains& gains, const trajectory::TrajectorySample& reference,
                          const RobotEstimate& estimate, double lag);

/// The rigid-body wheel commands of a body twist: each wheel's velocity v + ω × r_i as an angle (modulo π nearest
/// `near`) and a signed rim speed; a wheel whose velocity is below 1e-9 m/s keeps `fallback`'s angle.
WheelCommand twist_command(const Robot& robot, const BodyTwist& twist, const std::array<double, 4>& near,
                           const std::array<double, 4>& fallback);

/// `angle` or `angle` + π, whichever is nearer `near`, in (−π, π]; `speed` flips sign with it.
void nearest_equivalent(double near, double& angle, double& speed);

}  // namespace quadsteer::tracking
