// Motions of the 4WIS robot in each mode, and their exact closed-form integration.
// A MotionPiece is one constant-input stretch (a search step, or one segment of an analytic curve): the
// centre travels along a circle or line (its course turning at `course_rate` per metre) while the heading
// turns at `yaw_rate` per metre — equal in ackermann/lateral, zero in parallel, and a pure rotation in spin.
#pragma once

#include "quadsteer/kinematics/geometry.hpp"
#include "quadsteer/kinematics/robot.hpp"

namespace quadsteer {

/// The cost-relevant description of a motion: mode, direction, steer input, arc length.
struct Motion {
  Mode mode = Mode::ackermann;
  int direction = 1;    ///< +1 forward, −1 reverse along the mode's effective forward axis
  double steer = 0.0;   ///< φ [rad]: steer angle (ackermann, lateral), travel direction (parallel), 0 (spin)
  double length = 0.0;  ///< arc length travelled [m] (spin: the wheels' arc length)
};

struct MotionPiece {
  Motion motion;
  Pose start;
  double course = 0.0;       ///< world direction of the centre's travel at the start [rad]
  double course_rate = 0.0;  ///< d(course)/ds [1/m]
  double yaw_rate = 0.0;     ///< dθ/ds [1/m]
  bool translates = true;    ///< false for spin: the centre stays put, s measures the wheels' arc

  /// Ackermann or lateral with a constant steer angle φ (|φ| ≤ φmax) and direction d.
  static MotionPiece steered(const Robot& robot, Mode mode, const Pose& start, int direction, double steer,
                             double length);
  /// Ackermann or lateral along a path of signed curvature κ (positive: turning left in the mode's
  /// frame) — the steer angle is the one producing κ. Used for Reeds–Shepp segments.
  static MotionPiece with_curvature(const Robot& robot, Mode mode, const Pose& start, int direction,
                                    double curvature, double length);
  /// Parallel translation, heading fixed, travel direction `direction_rel` (relative to the heading) at
  /// the start, the course turning at `course_rate` per metre (0: a straight translation).
  static MotionPiece parallel(const Pose& start, double direction_rel, double course_rate, double length);
  /// Spin in place by `yaw` radians; the length is the wheels' arc |yaw|·√(L²+W²)/2.
  static MotionPiece spin(const Robot& robot, const Pose& start, double yaw);

  double length() const { return motion.length; }
  Pose pose_at(double s) const;
  Pose end() const { return pose_at(motion.length); }
  /// Travel direction relative to the heading at arc length s (parallel's steer input along an arc).
  double relative_course_at(double s) const;
};

}  // namespace quadsteer
