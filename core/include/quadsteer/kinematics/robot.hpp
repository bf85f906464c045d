// The 4WIS robot: parameters (paper Table I), motion modes, and the wheel kinematics of
// "Problem Definition" (wheel positions eq. 3, body motion eq. 4, Ackermann wheel angles/speeds eq. 5).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "quadsteer/kinematics/geometry.hpp"

namespace quadsteer {

/// Motion modes. The paper's three, plus spin (zero-radius turning, an extension, off by default).
enum class Mode : int { ackermann = 0, lateral = 1, parallel = 2, spin = 3 };
constexpr int kModeCount = 4;
constexpr std::array<Mode, kModeCount> kAllModes{Mode::ackermann, Mode::lateral, Mode::parallel, Mode::spin};

std::string_view mode_name(Mode m);
std::optional<Mode> mode_from_name(std::string_view name);

/// Paper Table I. Angles are stored in radians; scenario files give them in degrees.
struct RobotParams {
  double length = 1.00;                      ///< body length 2l [m]
  double width = 0.62;                       ///< body width 2w [m]
  double wheelbase = 0.68;                   ///< L [m]
  double track = 0.52;                       ///< W [m]
  double max_steer = deg_to_rad(30.0);       ///< φmax [rad]
  double max_steer_rate = deg_to_rad(360.0); ///< φ̇max [rad/s]
  double v_ref = 1.0;                        ///< reference velocity [m/s]
  double dt = 0.2;                           ///< sampling time Δt [s]
  double t_switch = 0.5;                     ///< mode switch time [s]
  double a_max = 2.0;                        ///< maximum acceleration [m/s²]
};

/// Throws std::invalid_argument naming the first parameter outside its accepted range (common/limits.hpp). World
/// calls it: the planner's arithmetic is only defined inside those ranges.
void require_accepted(const RobotParams& params);

/// Steering angle (relative to the body's +x axis, radians) and signed rolling speed of one wheel.
struct WheelState {
  double angle = 0.0;
  double speed = 0.0;
};

/// Wheels in the paper's order: front-left, front-right, rear-left, rear-right.
using WheelStates = std::array<WheelState, 4>;

/// Body-frame velocity of the centre and yaw rate.
struct BodyTwist {
  double vx = 0.0;     ///< along the body's longitudinal axis [m/s]
  double vy = 0.0;     ///< to the body's left [m/s]
  double omega = 0.0;  ///< yaw rate [rad/s], counter-clockwise positive
};

class Robot {
 public:
  explicit Robot(const RobotParams& params = {});

  const RobotParams& params() const { return params_; }

  /// Δs = v_ref·Δt: the arc length of one search step.
  double step_length() const { return params_.v_ref * params_.dt; }

  /// κ_ackermann = 2·tan(φmax)/L, κ_lateral = 2·tan(φmax)/W, κ_parallel = φ̇max/v_ref (curvature of the
  /// centre's path, the heading staying fixed); spin has no translational path and returns +inf.
  double max_curvature(Mode mode) const;

  /// C_switch = v_ref·t_switch + v_ref²/a_max; at the start node the robot is at rest, so only
  /// half of the acceleration part applies (paper, "Cost and Heuristic Functions").
  double switch_cost(bool at_start) const;

  /// Wheel position (x_i, y_i) in the body frame, paper eq. (3); i = 0..3 in FL, FR, RL, RR order.
  Vec2 wheel_position(int i) const;

  /// Radius of the circle through the four wheel contact points, √(L²+W²)/2.
  double wheel_circle_radius() const;

  /// Footprint radii about the centre: inscribed min(length, width)/2, circumscribed half-diagonal.
  double inscribed_radius() const;
  double circumscribed_radius() const;

  /// Inverse kinematics: the four wheel states for a mode and control input (v, φ).
  ///  - ackermann: v is the centre's longitudinal speed, φ the virtual steer angle (turning radius
  ///    L/(2·tanφ), front and rear counter-steered, eq. 5).
  ///  - lateral: the same in the frame whose forward axis is the body's right side (θ − π/2), with the
  ///    track W acting as wheelbase; v > 0 moves the robot to its right.
  ///  - parallel: φ is the travel direction relative to the heading; all wheels at φ with speed v.
  ///  - spin: rotation in place; v is each wheel's rim speed (v > 0 counter-clockwise), φ is ignored.
  /// Wheel angles are given in (-π, π]; φ = 0 is handled without division by zero.
  WheelStates inverse_kinematics(Mode mode, double v, double phi) const;

  /// Forward kinematics, paper eq. (4) with each wheel's own speed v_i: the body twist produced by
  /// the four wheel states (their least-squares rigid-body fit).
  BodyTwist forward_kinematics(const WheelStates& wheels) const;

  /// The body twist a mode's control input (v, φ) commands; inverse_kinematics realises it exactly.
  BodyTwist commanded_twist(Mode mode, double v, double phi) const;

 private:
  RobotParams params_;
};

}  // namespace quadsteer
