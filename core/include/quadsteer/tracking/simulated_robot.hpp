// A simulated 4WIS robot with real actuators: each wheel's steering follows its command through a first-order lag
// and no faster than φ̇max, each wheel's rim speed through an acceleration limit and a speed limit; the body moves
// with the least-squares rigid motion of the four wheel velocities (Robot::forward_kinematics, paper eq. 4), the
// wheels pointing where the actuator is plus their offset and rolling at their rim speed less their slip. The pose
// is integrated exactly for the twist held over each fixed step (a circular arc).
#pragma once

#include <array>

#include "quadsteer/kinematics/robot.hpp"

namespace quadsteer::tracking {

struct ActuatorLimits {
  std::array<double, 4> steer_time_constant{0.05, 0.05, 0.05, 0.05};  ///< each steering actuator's first-order lag [s]
  double steer_rate = 0.0;            ///< its rate limit φ̇max [rad/s]
  double wheel_speed = 0.0;           ///< each wheel's rim speed limit [m/s]
  double wheel_acceleration = 0.0;    ///< each wheel's rim acceleration limit [m/s²]
};

/// What the robot's wheels are told: a steering angle (relative to the body's +x axis) and a rim speed each.
using WheelCommand = WheelStates;

class SimulatedRobot {
 public:
  /// At rest at `start` with the wheels at `wheel_angles`. `steer_offsets` are added to where each actuator points.
  SimulatedRobot(const Robot& robot, const ActuatorLimits& limits, const Pose& start,
                 const std::array<double, 4>& wheel_angles, const std::array<double, 4>& steer_offsets, double dt);

  /// Advances one step under `command`, each wheel rolling `1 − slip[i]` of its rim speed over the ground.
  void step(const WheelCommand& command, const std::array<double, 4>& slip);

  /// Moves the robot by `offset` (in its own frame) without a word to its wheels.
  void displace(const Pose& offset) { pose_ = to_world(pose_, offset); }

  const Pose& pose() const { return pose_; }
  /// The actuators' states (what the encoders read): angle before the offset, rim speed before the slip.
  const WheelStates& wheels() const { return wheels_; }
  /// The body twist of the last step.
  const BodyTwist& twist() const { return twist_; }
  /// Whether every wheel's rim speed is below `speed` [m/s].
  bool at_rest(double speed = 1e-3) const;

 private:
  const Robot* robot_;
  ActuatorLimits limits_;
  Pose pose_;
  WheelStates wheels_{};
  std::array<double, 4> offsets_{};
  BodyTwist twist_;
  double dt_;
  std::array<double, 4> lag_gain_{};  ///< the fraction of the remaining error each lag removes per step (bilinear rule)
};

}  // namespace quadsteer::tracking
