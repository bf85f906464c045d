// Closed-loop tracking of a trajectory (beyond the paper, which reports a hardware test): the simulated robot of
// simulated_robot.hpp, driven at a fixed rate by the per-mode controllers of controllers.hpp from a disturbed pose
// estimate, measured against the trajectory's state at the same instant. It reads a Trajectory and the World and
// knows nothing of the search. docs/tracking.md has the model, the laws and the metrics.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "quadsteer/common/limits.hpp"
#include "quadsteer/tracking/controllers.hpp"
#include "quadsteer/tracking/disturbances.hpp"
#include "quadsteer/tracking/simulated_robot.hpp"
#include "quadsteer/trajectory/trajectory.hpp"
#include "quadsteer/world/world.hpp"

namespace quadsteer::tracking {

/// A push: at `time` the robot's true pose jumps by the offsets, in its own frame at that instant (a bump, a
/// localisation reset, or at time 0 a start off the trajectory). It is not told: the controller sees it only through
/// the pose estimate.
struct Push {
  bool enabled = false;
  double time = 0.0;          ///< [s]
  double longitudinal = 0.0;  ///< along the body's +x axis [m]
  double lateral = 0.0;       ///< to the body's left [m]
  double heading = 0.0;       ///< [rad]
};

struct TrackingOptions {
  std::uint64_t seed = 1;                     ///< the disturbances' generator
  NoiseLevel noise = NoiseLevel::moderate;    ///< "default"
  double rate = 100.0;                        ///< control and integration rate [Hz]
  double sample_period = 0.05;                ///< recorded samples every this many seconds [s]
  double steer_time_constant = 0.05;          ///< the steering actuators' lag [s]
  double wheel_speed_factor = 2.0;            ///< rim speed limit as a multiple of the trajectory's v_max
  double wheel_acceleration_factor = 2.0;     ///< rim acceleration limit as a multiple of a_max
  double settle_time = 3.0;                   ///< how long past the planned end the robot may take to stop [s]
  double goal_tolerance = 0.10;               ///< success: the robot stops within this of the goal [m]
  double switch_radius = 0.5;                 ///< "near a switch": the reference within this of a switch point [m]
  ControllerGains gains;
  Push push;                                  ///< none unless enabled
};

/// A real-valued option of `Owner` (the options, their gains, the push): its key, where it is stored, the range
/// common/limits.hpp accepts. The tables below are what require_accepted checks and io's JSON reader reads and writes.
template <class Owner>
struct RealOption {
  const char* key;
  double Owner::*member;
  limits::Range range;
};

inline constexpr RealOption<TrackingOptions> kRealOptions[] = {
    {"rate", &TrackingOptions::rate, limits::kTrackingRate},
    {"sample_period", &TrackingOptions::sample_period, limits::kTrackingSamplePeriod},
    {"steer_time_constant", &TrackingOptions::steer_time_constant, limits::kSteerTimeConstant},
    {"wheel_speed_factor", &TrackingOptions::wheel_speed_factor, limits::kWheelLimitFactor},
    {"wheel_acceleration_factor", &TrackingOptions::wheel_acceleration_factor, limits::kWheelLimitFactor},
    {"settle_time", &TrackingOptions::settle_time, limits::kSettleTime},
    {"goal_tolerance", &TrackingOptions::goal_tolerance, limits::kGoalTolerance},
    {"switch_radius", &TrackingOptions::switch_radius, limits::kSwitchRadius},
};

inline constexpr RealOption<ControllerGains> kGainOptions[] = {
    {"along", &ControllerGains::along, limits::kGain},
    {"lateral", &ControllerGains::lateral, limits::kGain},
    {"heading", &ControllerGains::heading, limits::kGain},
    {"cross", &ControllerGains::cross, limits::kGain},
    {"yaw", &ControllerGains::yaw, limits::kGain},
    {"steer_margin", &ControllerGains::steer_margin, limits::kSteerMargin},
    {"steer_feedback", &ControllerGains::steer_feedback, limits::kGain},
    {"fade_speed", &ControllerGains::fade_speed, limits::kFade},
    {"fade_yaw_rate", &ControllerGains::fade_yaw_rate, limits::kFade},
    {"depart_tolerance", &ControllerGains::depart_tolerance, limits::kDepartTolerance},
    {"slow_misalignment", &ControllerGains::slow_misalignment, limits::kDepartTolerance},
    {"stop_misalignment", &ControllerGains::stop_misalignment, limits::kDepartTolerance},
};

inline constexpr RealOption<Push> kPushOptions[] = {
    {"time", &Push::time, limits::kPushTime},
    {"longitudinal", &Push::longitudinal, limits::kPushOffset},
    {"lateral", &Push::lateral, limits::kPushOffset},
    {"heading", &Push::heading, limits::kPushHeading},
};

/// Throws std::invalid_argument naming the first option outside common/limits.hpp's tracking ranges.
void require_accepted(const TrackingOptions& options);

/// The tracking errors of a pose against the reference, in the reference's frame of travel: its direction of motion
/// while it drives (the centre's course), the mode's forward axis at rest and in spin.
struct TrackingError {
  double longitudinal = 0.0;  ///< ahead of the reference (+) or behind (−) [m]
  double lateral = 0.0;       ///< to the left of it (+) [m]
  double heading = 0.0;       ///< θ − θ_ref, in (−π, π] [rad]
};
TrackingError tracking_error(const trajectory::TrajectorySample& reference, const Pose& pose);

struct TrackingSample {
  double t = 0.0;
  Pose pose;                         ///< the true pose
  Mode mode = Mode::ackermann;       ///< the reference's mode (what the controller drives in)
  TrackingError error;
  std::array<double, 4> commanded{};  ///< wheel angles commanded [rad]
  std::array<double, 4> actual{};     ///< wheel angles as they point (actuator plus offset) [rad]
};

/// Means and maxima of the absolute errors over the control steps of a part of the run (samples = 0: none).
struct ErrorStats {
  int steps = 0;
  double mean_lateral = 0.0, max_lateral = 0.0;
  double mean_longitudinal = 0.0, max_longitudinal = 0.0;
  double mean_heading = 0.0, max_heading = 0.0;
};

struct TrackingMetrics {
  ErrorStats overall;
  std::array<ErrorStats, kModeCount> per_mode{};  ///< by the reference's mode
  ErrorStats near_switches;                       ///< the reference within switch_radius of a switch point
  int switches = 0;                               ///< switch points in the trajectory
  double goal_position_error = 0.0;               ///< where the robot stopped, from the trajectory's end [m]
  double goal_heading_error = 0.0;                ///< [rad]
  double planned_time = 0.0;                      ///< the trajectory's execution time [s]
  double completion_time = 0.0;                   ///< when the robot came to rest at the end [s]
  bool settled = false;                           ///< it came to rest within settle_time of the planned end
  double min_clearance = 0.0;                     ///< the tracked footprint's, over every step [m]
  double min_clearance_time = 0.0;
  bool collision = false;                         ///< the tracked footprint touched an obstacle or the map border
  double collision_time = 0.0;                    ///< when first [s]
  bool success = false;                           ///< no collision, settled, and goal_position_error ≤ goal_tolerance
  double time_ms = 0.0;  ///< wall time track() took (a measurement, not a result) [ms]
};

struct TrackingResult {
  TrackingOptions options;
  Disturbances disturbances;
  std::array<double, 4> steer_offsets{};  ///< the run's draw [rad]
  std::array<double, 4> steer_time_constants{};  ///< each actuator's lag in the run: the option × its mismatch [s]
  double sample_period = 0.05;            ///< the period used (coarser than asked beyond trajectory::kMaxSamples)
  std::vector<TrackingSample> samples;
  TrackingMetrics metrics;
};

/// Drives `trajectory` (one make_trajectory returned for `world`) with the simulated robot. Deterministic: the same
/// trajectory, world and options give the same result on every platform. Throws std::invalid_argument for options
/// outside their ranges (require_accepted).
TrackingResult track(const trajectory::Trajectory& trajectory, const World& world, const TrackingOptions& options);

}  // namespace quadsteer::tracking
