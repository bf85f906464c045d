// The values the core accepts for every robot, planner and map parameter, in one place: the scenario reader
// refuses anything outside them with the JSON path (docs/scenario-format.md, "Accepted ranges"), and World and
// HybridAStar throw std::invalid_argument for them, so a library caller gets the same refusal.
//
// Why ranges and not just "> 0": a value the types allow can still break the arithmetic. max_steer_deg 1e-12
// turns the Ackermann radius into 1e11 m and every curve into a straight line to float precision; a_max 1e-320
// makes a mode switch cost 1e320; 5e-324 underflows to a zero step. The ranges below span every robot the
// planner is meant for (a 5 cm toy to a 50 m vehicle) with room to spare, and keep every derived quantity —
// turning radius, step length, switch cost, cell counts — finite, positive and far from overflow.
#pragma once

#include <stdexcept>
#include <string>

namespace quadsteer::limits {

/// A closed range [lo, hi].
struct Range {
  double lo;
  double hi;
  constexpr bool contains(double v) const { return v >= lo && v <= hi; }  // false for NaN
};

// --- robot (RobotParams; angles in degrees as scenario files give them) ------------------------------
inline constexpr Range kBodySize{0.05, 50.0};        ///< length, width [m]
inline constexpr Range kAxleSpacing{0.02, 50.0};     ///< wheelbase, track [m]
inline constexpr Range kMaxSteerDeg{1.0, 85.0};      ///< φmax [°]: beyond 85° the turning radius L/(2 tan φ) < 4 % of L
inline constexpr Range kMaxSteerRateDeg{1.0, 3600.0};  ///< φ̇max [°/s]
inline constexpr Range kSpeed{0.01, 30.0};           ///< v_ref [m/s]
inline constexpr Range kSamplingTime{0.01, 10.0};    ///< Δt [s]
inline constexpr Range kSwitchTime{0.0, 60.0};       ///< t_switch [s]
inline constexpr Range kAcceleration{0.01, 50.0};    ///< a_max [m/s²]

// --- planner (PlannerConfig) --------------------------------------------------------------------------
inline constexpr Range kXyResolution{0.005, 100.0};      ///< closed-set cell [m]
inline constexpr Range kSpinStepDeg{0.5, 90.0};          ///< one spin step [°]
inline constexpr Range kHeuristicWeight{1.0, 100.0};     ///< heuristic_weight, heuristic_weight_max
inline constexpr Range kPenalty{0.0, 1.0e4};             ///< the four cost weights
inline constexpr Range kAnalyticDistance{0.0, 1.0e6};    ///< analytic_expansion_distance [m]
inline constexpr Range kAnalyticRatio{0.1, 1.0e6};       ///< analytic_expansion_ratio
inline constexpr Range kImprovementRatio{0.0, 1.0e9};    ///< improvement_ratio (1e9: never stop for it)
inline constexpr Range kMaxGap{0.0, 1.0};                 ///< max_gap (1: stop at the first path)
inline constexpr Range kRefineReach{0.0, 100.0};          ///< refine_reach [m] (0: no curve replaces anything)
inline constexpr Range kClearance{0.0, 1.0};               ///< clearance [m]: the footprint grown by it on every side
inline constexpr Range kTimeLimitMs{1.0, 1.0e7};         ///< time_limit_ms (about 2.8 hours at most)
/// max_expansions: a search keeps about 300 bytes per expansion (its nodes, open list and cells; measured on
/// env1-s3), so the cap bounds a search's memory near 3 GB whatever the time limit.
inline constexpr int kMaxExpansions = 10'000'000;

/// A closed range of whole numbers [lo, hi].
struct IntRange {
  int lo;
  int hi;
  constexpr bool contains(long long v) const { return v >= lo && v <= hi; }
};
inline constexpr IntRange kThetaBins{8, 3600};          ///< theta_bins
inline constexpr IntRange kSteerSamples{1, 101};        ///< steer_samples
inline constexpr IntRange kParallelDirections{4, 360};  ///< parallel_directions

// --- map, poses and goal ------------------------------------------------------------------------------
inline constexpr Range kMapResolution{0.001, 100.0};  ///< map cell [m]
inline constexpr int kMaxCellsPerSide = 4000;         ///< map and closed-set cells along either side
inline constexpr double kMaxCoordinate = 1.0e9;       ///< |x|, |y| of the origin, poses and obstacle points [m]
inline constexpr double kMaxHeading = 1.0e6;          ///< |θ| [rad]: 2π's rounding error stays below 1e-9 rad
inline constexpr double kMaxGoalTolerance = 1.0e6;    ///< goal.tolerance.xy [m]

// --- trajectory back-end (trajectory::TrajectoryOptions) ----------------------------------------------
inline constexpr Range kSamplePeriod{0.001, 10.0};     ///< trajectory.sample_period [s]
inline constexpr Range kSmoothingLength{0.01, 10.0};   ///< trajectory.smoothing_length [m]
inline constexpr Range kKnotSpacing{0.01, 1.0};        ///< trajectory.knot_spacing [m]
inline constexpr Range kFreeClearance{0.01, 10.0};     ///< trajectory.free_clearance [m]

// --- closed-loop tracking (tracking::TrackingOptions) ----------------------------------------------------
inline constexpr Range kTrackingRate{10.0, 1000.0};           ///< tracking rate [Hz]
inline constexpr Range kTrackingSamplePeriod{0.001, 10.0};    ///< tracking sample_period [s]
inline constexpr Range kSteerTimeConstant{0.0, 1.0};          ///< steer_time_constant [s] (0: no lag)
inline constexpr Range kWheelLimitFactor{1.0, 10.0};          ///< wheel_speed_factor, wheel_acceleration_factor
inline constexpr Range kSettleTime{0.0, 60.0};                ///< settle_time [s]
inline constexpr Range kGoalTolerance{0.001, 100.0};          ///< tracking goal_tolerance [m]
inline constexpr Range kSwitchRadius{0.0, 100.0};             ///< switch_radius [m]
inline constexpr Range kGain{0.0, 1.0e3};                     ///< each controller gain
inline constexpr Range kFade{0.001, 100.0};                   ///< fade_speed [m/s], fade_yaw_rate [rad/s]
inline constexpr Range kDepartTolerance{0.001, 1.0};          ///< depart_tolerance [rad]
inline constexpr Range kSteerMargin{0.0, 2.0};                ///< steer_margin (a fraction of φmax)
inline constexpr Range kPushTime{0.0, 1.0e5};                ///< push.time [s]
inline constexpr Range kPushOffset{-1.0, 1.0};                ///< push.longitudinal, push.lateral [m]
inline constexpr Range kPushHeading{-0.5, 0.5};               ///< push.heading [rad]
/// The most control steps one run takes (about 5.5 hours at 100 Hz): a run is bounded whatever the trajectory.
inline constexpr double kMaxTrackingSteps = 2.0e6;

/// The motion primitives' collision-check poses, summed over every step (a few hundred with Table I values): a
/// robot that sweeps far per step over a fine map would otherwise need gigabytes before the search starts.
inline constexpr long long kMaxPrimitiveChecks = 1LL << 20;

/// Why a search step of `step` m cannot work with closed-set cells of `xy_resolution` m, or "" when it can: a
/// step shorter than a cell's side stays in its own (closed) cell from most poses, so the search stalls and
/// reports a false "no path" (Nav2's Smac planner makes its primitives at least a cell diagonal long).
std::string step_problem(double step, double xy_resolution);

/// "must be from 1 to 85, got 1e-12" — the text both the scenario reader and the core use.
std::string range_text(const Range& range);

/// Throws std::invalid_argument("<name>: must be from lo to hi, got v") unless `range` contains `value`.
void require(const char* name, double value, const Range& range);
/// The same for a whole number.
void require(const char* name, long long value, const IntRange& range);

}  // namespace quadsteer::limits
