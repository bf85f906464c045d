// The trajectory back-end (beyond the paper, which names it as future work): from the planner's geometric Path to a
// time-stamped motion a 4WIS robot can drive. The path is cut at every mode switch and cusp (drive_segment.hpp),
// each segment smoothed in its own mode with its end poses fixed (smoother.hpp), and driven as fast as the limits
// allow (time_profile.hpp): |v| ≤ v_max, |a| ≤ a_max, every wheel's steering rate ≤ φ̇max, at rest at every cusp
// and switch, where the robot dwells exactly as long as its slowest wheel needs to turn to the next mode's angle at
// φ̇max, and no less than t_switch per mode switch. The back-end reads a Path and the World; it knows nothing of
// the search. docs/trajectory.md has the details.
#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "quadsteer/path/path.hpp"
#include "quadsteer/trajectory/drive_segment.hpp"
#include "quadsteer/trajectory/smoother.hpp"
#include "quadsteer/trajectory/time_profile.hpp"
#include "quadsteer/world/world.hpp"

namespace quadsteer::trajectory {

struct TrajectoryOptions {
  bool enabled = true;           ///< plan_scenario computes the trajectory of a successful plan
  bool smooth = true;            ///< smooth the segments (false: drive the raw path, stopping at every steer step)
  std::optional<double> v_max;   ///< speed limit [m/s]; robot.v_ref when absent
  double sample_period = 0.05;   ///< samples every this many seconds (and at every phase boundary) [s]
  SmoothingOptions smoothing;
};

/// The most samples a trajectory holds: a longer one is sampled more coarsely, and says so (Trajectory).
constexpr int kMaxSamples = 20000;

/// What the robot is doing at a sample.
enum class Phase {
  drive,   ///< moving along a segment
  switch_mode,  ///< at rest, switching mode: wheels turning to the new mode's angles ("switch")
  steer,   ///< at rest turning the wheels without a mode switch: at the start, at a cusp, at a raw steer step
};
std::string_view phase_name(Phase phase);

struct WheelSample {
  double angle = 0.0;  ///< steering angle relative to the body's +x axis, in (−π, π] [rad]
  double rate = 0.0;   ///< its rate [rad/s]
  double speed = 0.0;  ///< signed rolling speed [m/s]
};

struct TrajectorySample {
  double t = 0.0;
  Pose pose;
  Mode mode = Mode::ackermann;
  int direction = 1;
  Phase phase = Phase::drive;
  int segment = 0;        ///< index into Trajectory::segments
  double s = 0.0;         ///< distance the centre has travelled since the start [m]
  double speed = 0.0;     ///< signed speed of the centre along the mode's forward axis (0 in spin) [m/s]
  double acceleration = 0.0;  ///< d|v|/dt along the segment (spin: of the wheels' rim) [m/s²]
  double steer = 0.0;     ///< the mode's input φ while driving: steer angle, or parallel's travel direction (0 at rest)
  BodyTwist twist;        ///< body-frame velocity and yaw rate
  std::array<WheelSample, 4> wheels{};  ///< FL, FR, RL, RR
};

/// One drive segment as driven, with the dwell at rest that precedes it.
struct TrajectorySegment {
  DriveSegment drive;  ///< the form driven: smoothed, or raw (see smoothing)
  SmoothingStatus smoothing = SmoothingStatus::not_needed;
  Mode mode_before = Mode::ackermann;  ///< the mode during the previous segment
  double start_time = 0.0;   ///< when the dwell begins [s]
  double dwell = 0.0;        ///< time at rest before moving: max(t_switch·switches, slowest wheel's turn / φ̇max)
  double end_time = 0.0;     ///< when it comes to rest at its end [s]
  double raw_duration = 0.0; ///< the raw form's driving time (without the dwell) [s]
  double length = 0.0;       ///< the centre's path length of the form driven (0 in spin) [m]
  double distance_before = 0.0;  ///< the centre's distance travelled before the segment [m]
  double max_curvature = 0.0;    ///< of the form driven [1/m] (0 in spin)
  double curvature_limit = 0.0;  ///< the mode's κ_max [1/m] (+inf in spin)
  SpeedProfile profile;
  /// Wheel angles when the dwell begins and each wheel's turn during it (modulo π, wheel_turn).
  std::array<double, 4> dwell_from{};
  std::array<double, 4> dwell_turn{};
  /// Stretches between stops: from node stretch_start[i] the physical wheels are inverse_kinematics' turned by
  /// π where flipped[i][w] (turning a wheel half round and rolling backwards is the same motion).
  std::vector<int> stretch_start;
  std::vector<std::array<bool, 4>> flipped;
  bool in_place = false;     ///< a final switch at the goal: no motion, only the dwell

  double depart_time() const { return start_time + dwell; }
};

struct TrajectoryMetrics {
  double execution_time = 0.0;      ///< [s]
  double raw_execution_time = 0.0;  ///< the raw path driven within the same limits [s]
  double max_speed = 0.0;
  double max_acceleration = 0.0;
  double max_wheel_steer_rate = 0.0;  ///< [rad/s]
  double min_clearance = 0.0;         ///< footprint to the nearest obstacle cell or map border [m]
  double min_clearance_time = 0.0;    ///< when [s]
  double length = 0.0;                ///< the centre's path length as driven [m]
  int smoothed_segments = 0;
  double time_ms = 0.0;  ///< wall time make_trajectory took (a measurement, not a result) [ms]
};

struct Trajectory {
  Pose start;  ///< where the robot stands at t = 0
  Mode start_mode = Mode::ackermann;
  MotionLimits limits;
  double sample_period = 0.05;        ///< the period used (larger than requested only beyond kMaxSamples)
  double requested_sample_period = 0.05;
  std::vector<TrajectorySegment> segments;
  std::vector<TrajectorySample> samples;
  TrajectoryMetrics metrics;
};

/// The motion limits of `robot` under `options`.
MotionLimits motion_limits(const Robot& robot, const TrajectoryOptions& options);

/// The trajectory of `path` (a path the planner returned for `world`). Deterministic: the same path and options give
/// the same trajectory. Throws std::invalid_argument for options outside common/limits.hpp's ranges (the scenario reader's).
Trajectory make_trajectory(const Path& path, const World& world, const TrajectoryOptions& options);
/// The same with the clearance metric measured against `measured_against` (the robot's true footprint when `world`'s is
/// grown by planner.clearance; it must be a checker of the same map).
Trajectory make_trajectory(const Path& path, const World& world, const TrajectoryOptions& options,
                           const FootprintChecker& measured_against);

/// The state at time t of a trajectory's timeline (t clamped to [0, execution_time]).
TrajectorySample sample_at(const Trajectory& trajectory, const Robot& robot, double t);

}  // namespace quadsteer::trajectory
