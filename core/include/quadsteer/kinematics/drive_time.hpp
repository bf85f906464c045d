// Driving time of a path's raw form, element by element: what the time objective minimises (docs/planner.md,
// "Planning for time"). The model is the trajectory back-end's for the raw path (trajectory/trajectory.hpp,
// raw_execution_time), so that the two agree to rounding:
//   - a run is a stretch of one input between two stops; it is driven from rest to rest at |v| ≤ v_max,
//     |a| ≤ a_max, and on each piece no faster than its wheels can steer (φ̇max / their turn per metre);
//   - the robot stops at every cusp, mode switch and change of input (a raw steer step), and there turns its wheels
//     at φ̇max to the next input's angles, modulo π (a wheel half a turn round rolls the other way); at a mode switch
//     it stands for no less than t_switch per switch.
// Markov form: the clock always reads the time at rest at the end of what was added. A piece that drives on without
// a stop adds the run's rest-to-rest time with it less the time without it, so a path's increments add up exactly
// to its driving time, and each depends only on the run so far (its start time and its stretches).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "quadsteer/kinematics/motion.hpp"
#include "quadsteer/kinematics/robot.hpp"

namespace quadsteer {

struct MotionLimits {
  double v_max = 1.0;       ///< [m/s]; in spin the wheels' rim speed
  double a_max = 2.0;       ///< [m/s²]; in spin the rim's
  double steer_rate = 6.0;  ///< every wheel's |dφ_i/dt| [rad/s]
};

/// The robot's limits: v_max (v_ref when absent), a_max, φ̇max.
MotionLimits drive_limits(const Robot& robot, const std::optional<double>& v_max = std::nullopt);

/// The largest speed on a stretch whose wheels turn `slope` rad per metre: φ̇max / slope (less a 1e-9 reserve for
/// rounding), v_max at most.
double steering_rate_cap(double slope, const MotionLimits& limits);

/// Each wheel's rotation modulo π from `from` to `to`, in (−π/2, π/2].
double wheel_turn(double from, double to);
/// The largest |wheel_turn| over the four wheels [rad].
double largest_wheel_turn(const WheelStates& from, const WheelStates& to);

/// Within this of a quarter turn a wheel's turn is a tie: either way round takes as long, and the trajectory turns the
/// wheel to the target's own angle rather than half a turn from it (trajectory.cpp, plan_turn) [rad].
constexpr double kQuarterTurnTie = 1e-3;
/// The turn a stop allows a wheel from `from` to `to`: |wheel_turn|, or at a tie the longer way, π − |wheel_turn|,
/// which way the trajectory turns it depending on how the wheel stands (half a turn round or not).
double dwell_turn(double from, double to);
/// The largest dwell_turn over the four wheels: a stop's turning time is this / φ̇max [rad].
double largest_dwell_turn(const WheelStates& from, const WheelStates& to);

/// A stretch of a run at one speed cap.
struct RunInterval {
  double length = 0.0;  ///< [m] (spin: the wheels' arc)
  double cap = 0.0;     ///< [m/s]
};

/// The fastest time along `count` stretches from rest to rest, each at most its cap, |a| ≤ a_max: the classic
/// two-pass profile (forward accelerating, backward braking, caps at the joins).
double run_time(const RunInterval* intervals, int count, double a_max);

/// What the clock needs to know of a piece besides its length (DriveTimer::input_of; the search keeps it with each
/// step, so that no step's wheel angles are computed twice).
struct PieceInput {
  Mode mode = Mode::ackermann;
  int direction = 1;
  int sense = 1;                   ///< spin's turning sense
  double start_course = 0.0;       ///< parallel: the travel direction relative to the heading where it starts
  double end_course = 0.0;         ///< and where it ends
  double cap = 0.0;                ///< the speed cap on it [m/s]
  WheelStates start_wheels{};      ///< wheel angles where it starts, at rest
  WheelStates end_wheels{};        ///< and where it ends
};

/// The clock's reading after some elements.
struct DriveState {
  /// Stretches of one run kept in place; a longer run (refinement's chains of parallel arcs) moves to long_run.
  static constexpr int kInlineIntervals = 8;

  double time = 0.0;       ///< at rest at the end of what was added [s]
  double run_start = 0.0;  ///< when the current run left its stop [s]
  /// The current run's stretches, consecutive ones at the same cap merged: the first run_intervals of `run`, or all
  /// of long_run when that is not empty. The search's runs are one stretch at v_max.
  std::array<RunInterval, kInlineIntervals> run{};
  int run_intervals = 0;     ///< 0: at rest after a stop, a switch or at the start
  std::vector<RunInterval> long_run;
  int pending_switches = 0;  ///< switches since the last piece (their t_switch is in `time` already)
  Mode mode = Mode::ackermann;  ///< the mode now (after a pending switch, the new one)
  /// The input driven last, for continuity and the wheels' turn at the next stop (at the start: the wheels at rest
  /// in the start mode).
  PieceInput last;

  double run_length() const;
  const RunInterval* intervals() const { return long_run.empty() ? run.data() : long_run.data(); }
};

/// The time model for one robot within one set of limits.
class DriveTimer {
 public:
  DriveTimer(const Robot& robot, const MotionLimits& limits);

  const MotionLimits& limits() const { return limits_; }

  /// At rest at the start, the wheels as inverse_kinematics has them for `mode` at zero input.
  DriveState start(Mode mode) const;
  /// The state of a search node from what it keeps: the time, its run's start and length (one stretch at v_max: the
  /// search's steps all run at v_max), the last piece it drove (nullptr: none since the start, the wheels at rest in
  /// `rest_mode`), and the switches since.
  DriveState resume(const PieceInput* last_piece, Mode rest_mode, Mode mode, double time, double run_start,
                    double run_length, int pending_switches) const;

  PieceInput input_of(const MotionPiece& piece) const;
  void add_piece(DriveState& state, const MotionPiece& piece) const { add_piece(state, piece.length(), input_of(piece)); }
  /// A piece of `length` whose input_of is `input`.
  void add_piece(DriveState& state, double length, const PieceInput& input) const;
  void add_switch(DriveState& state, Mode to) const;
  /// The time at the goal: `state` with the dwell of its pending switches (if any) to the wheels of its mode at rest.
  double finish(const DriveState& state) const;

  /// Whether a piece of `input` drives on from `state` without a stop.
  bool continues(const DriveState& state, const PieceInput& input) const;

 private:
  WheelStates wheels_of(const MotionPiece& piece, double s) const;
  double dwell(const DriveState& state, const WheelStates& next) const;

  const Robot& robot_;
  MotionLimits limits_;
};

}  // namespace quadsteer
