// Internal header, installed because a public header includes it: not part of the stable API (docs/packaging.md).
// Segmentation for the trajectory back-end: a planned Path cut at every mode switch and every cusp into drive
// segments, each one mode and one direction of travel, whose end poses never move. A cusp is a reversal of the
// direction (ackermann, lateral), of the turning sense (spin), or a turn of the travel direction by more than 90°
// (parallel, which has no direction of its own). The robot is at rest at both ends of every segment.
#pragma once

#include <array>
#include <vector>

#include "quadsteer/kinematics/drive_time.hpp"
#include "quadsteer/kinematics/robot.hpp"
#include "quadsteer/path/path.hpp"
#include "quadsteer/trajectory/curvature_curve.hpp"

namespace quadsteer::trajectory {

struct DriveSegment {
  Mode mode = Mode::ackermann;
  int direction = 1;        ///< +1 forward, −1 reverse along the mode's forward axis (+1 in parallel and spin)
  int switches_before = 0;  ///< mode switches in place just before the segment
  Pose start_pose;          ///< the path's pose at the segment's start: fixed
  Pose end_pose;            ///< and at its end: fixed
  /// ackermann, lateral, parallel: the centre's path. θ = course − heading_offset in ackermann and lateral; the
  /// heading stays start_pose.theta in parallel.
  CurvatureCurve curve;
  double heading_offset = 0.0;
  double yaw = 0.0;  ///< spin: the signed rotation [rad]

  bool translates() const { return mode != Mode::spin; }
  /// The distance the segment's profile is parameterized by: the centre's arc length, or in spin the wheels'
  /// arc |yaw|·√(L²+W²)/2.
  double length(const Robot& robot) const;
};

/// The path's segments, and the mode switches left at its end (to the goal's mode), in place at the last pose.
struct SegmentedPath {
  std::vector<DriveSegment> segments;
  int final_switches = 0;
  Mode start_mode = Mode::ackermann;
  Mode end_mode = Mode::ackermann;  ///< the mode after the final switches
  Pose end_pose;
};

/// Splits `path` (as make_path builds it) into drive segments. Each front-end piece becomes one curve interval of its
/// constant curvature: the raw form of every segment.
SegmentedPath split_into_segments(const Path& path);

/// The mode's steering input at arc length s of a translating segment (inside `interval`): the virtual steer
/// angle φ in ackermann and lateral, the travel direction relative to the heading in parallel; 0 in spin.
double steer_at(const DriveSegment& segment, const Robot& robot, double s, int interval);

/// The pose at arc length s (spin: at wheel arc s).
Pose pose_at(const DriveSegment& segment, const Robot& robot, double s, int interval);
Pose pose_at(const DriveSegment& segment, const Robot& robot, double s);

/// The signed input speed of Robot::inverse_kinematics and commanded_twist for `speed` ≥ 0 along the segment: along
/// the direction in ackermann and lateral, the rim speed's sense of rotation in spin.
double commanded_speed(const DriveSegment& segment, double speed);

/// Robot::inverse_kinematics at s for a centre speed (spin: wheel rim speed) `speed` ≥ 0 along the segment.
WheelStates wheels_at(const DriveSegment& segment, const Robot& robot, double s, int interval, double speed);


/// dφ_i/ds of the four wheels at s (FL, FR, RL, RR) [rad/m]: times the speed, their steering rates. Exact, from
/// the counter-steer geometry of Robot::inverse_kinematics (d/dt atan2(B·t, B ∓ T·t) = B² / ((B·t)² + (B ∓ T·t)²)
/// for t = tan φ); 0 on constant-curvature intervals and in spin.
std::array<double, 4> wheel_angle_slopes(const DriveSegment& segment, const Robot& robot, double s, int interval);

/// The largest |dφ_i/ds| over the four wheels anywhere in curve interval `interval` (exact).
double max_wheel_angle_slope(const DriveSegment& segment, const Robot& robot, int interval);

}  // namespace quadsteer::trajectory
