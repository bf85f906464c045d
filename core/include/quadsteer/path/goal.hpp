// Where a path must end: a goal pose, exact by default, or a region around it (docs/scenario-format.md, "goal").
// An exact goal is reached within kGoalPositionSlack and kGoalHeadingSlack — rounding, not tolerance.
#pragma once

#include <array>
#include <optional>

#include "quadsteer/kinematics/geometry.hpp"
#include "quadsteer/kinematics/robot.hpp"

namespace quadsteer {

/// How far a path's end may lie from an exact goal pose: floating-point rounding of the analytic curves.
constexpr double kGoalPositionSlack = 1e-6;  ///< [m]
constexpr double kGoalHeadingSlack = 1e-6;   ///< [rad]

/// A goal region. The defaults are an exact pose.
struct GoalTolerance {
  double xy = 0.0;           ///< [m] the path may end this far from the goal position
  double heading = 0.0;      ///< [rad] and this far from the goal heading
  bool any_heading = false;  ///< the goal gives no heading: any final heading will do
};

struct Goal {
  Pose pose;                 ///< position and (unless tolerance.any_heading) heading
  std::optional<Mode> mode;  ///< when set, the path must end in this mode
  GoalTolerance tolerance;

  /// Distance from `p` to the region's position part [m] (0 inside).
  double position_residual(const Pose& p) const;
  /// Heading change still needed from `theta` to lie in the region's heading part [rad] (0 inside).
  double heading_residual(double theta) const;
  /// Whether a path ending at `p` ends in the region (with the rounding slack above).
  bool reached_by(const Pose& p) const;
};

/// The poses an analytic curve from `from` aims at to end in the goal: always the goal position; the goal
/// heading when the goal has one, and `from`'s heading brought into the accepted range when that differs from
/// it; for a goal without a heading, `from`'s own heading and the bearing from `from` to the goal both ways
/// (a curve ending on a straight run towards the goal). Returns how many of `out` are set (1 to 3).
int goal_targets(const Goal& goal, const Pose& from, std::array<Pose, 3>& out);

}  // namespace quadsteer
