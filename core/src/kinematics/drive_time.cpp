#include "quadsteer/kinematics/drive_time.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace quadsteer {

namespace {

/// Wheel angles closer than this across a join count as continuous there [rad] (the trajectory's rule: a smoothed
/// stretch meets a kept raw piece with its angles equal to about 1e-8 rad).
constexpr double kAngleJump = 1e-6;
/// The steering-rate cap keeps this fraction in reserve for rounding.
constexpr double kSlopeReserve = 1e-9;

double wheelbase_of(const Robot& robot, Mode mode) {
  return mode == Mode::lateral ? robot.params().track : robot.params().wheelbase;
}

/// One stretch from speed v0 to v1 over `length` at most `cap`: accelerate, cruise, brake.
double stretch_time(double length, double cap, double v0, double v1, double a) {
  const double meet = 0.5 * (v0 * v0 + v1 * v1) + a * length;
  const double top = std::max({std::min(cap, std::sqrt(meet)), v0, v1});
  const double d1 = (top * top - v0 * v0) / (2 * a), d3 = (top * top - v1 * v1) / (2 * a);
  const double cruise = std::max(0.0, length - d1 - d3);
  return (top - v0) / a + (top > 0 ? cruise / top : 0.0) + (top - v1) / a;
}

}  // namespace

MotionLimits drive_limits(const Robot& robot, const std::optional<double>& v_max) {
  return {v_max.value_or(robot.params().v_ref), robot.params().a_max, robot.params().max_steer_rate};
}

double steering_rate_cap(double slope, const MotionLimits& limits) {
  if (!(slope > 0)) return limits.v_max;
  return std::min(limits.v_max, limits.steer_rate / (slope * (1.0 + kSlopeReserve)));
}

double wheel_turn(double from, double to) {
  double d = normalize_angle(to - from);
  if (d > kPi / 2) d -= kPi;
  if (d <= -kPi / 2) d += kPi;
  return d;
}

double largest_wheel_turn(const WheelStates& from, const WheelStates& to) {
  double turn = 0.0;
  for (int i = 0; i < 4; ++i) turn = std::max(turn, std::abs(wheel_turn(from[i].angle, to[i].angle)));
  return turn;
}

double dwell_turn(double from, double to) {
  const double turn = std::abs(wheel_turn(from, to));
  return std::abs(turn - kPi / 2) < kQuarterTurnTie ? std::max(turn, kPi - turn) : turn;
}

double largest_dwell_turn(const WheelStates& from, const WheelStates& to) {
  double turn = 0.0;
  for (int i = 0; i < 4; ++i) turn = std::max(turn, dwell_turn(from[i].angle, to[i].angle));
  return turn;
}

double run_time(const RunInterval* intervals, int count, double a_max) {
  if (count <= 0) return 0.0;
  if (count == 1) return stretch_time(intervals[0].length, intervals[0].cap, 0.0, 0.0, a_max);
  // Node speeds: 0 at both ends, the lower cap at each join; then reachable forwards and backwards.
  std::vector<double> v(static_cast<std::size_t>(count) + 1, 0.0);
  for (int k = 1; k < count; ++k) v[static_cast<std::size_t>(k)] = std::min(intervals[k - 1].cap, intervals[k].cap);
  for (int k = 0; k < count; ++k) {
    const auto i = static_cast<std::size_t>(k);
    v[i + 1] = std::min(v[i + 1], std::sqrt(v[i] * v[i] + 2.0 * a_max * intervals[k].length));
  }
  for (int k = count; k > 0; --k) {
    const auto i = static_cast<std::size_t>(k);
    v[i - 1] = std::min(v[i - 1], std::sqrt(v[i] * v[i] + 2.0 * a_max * intervals[k - 1].length));
  }
  double t = 0.0;
  for (int k = 0; k < count; ++k) {
    const auto i = static_cast<std::size_t>(k);
    t += stretch_time(intervals[k].length, intervals[k].cap, v[i], v[i + 1], a_max);
  }
  return t;
}

double DriveState::run_length() const {
  double length = 0.0;
  for (int k = 0; k < run_intervals; ++k) length += intervals()[k].length;
  return length;
}

DriveTimer::DriveTimer(const Robot& robot, const MotionLimits& limits) : robot_(robot), limits_(limits) {}

DriveState DriveTimer::start(Mode mode) const {
  DriveState s;
  s.mode = s.last.mode = mode;
  s.last.start_wheels = s.last.end_wheels = robot_.inverse_kinematics(mode, 0.0, 0.0);
  return s;
}

DriveState DriveTimer::resume(const PieceInput* last_piece, Mode rest_mode, Mode mode, double time, double run_start,
                              double run_length, int pending_switches) const {
  DriveState s = start(rest_mode);
  if (last_piece) s.last = *last_piece;
  s.mode = mode;
  s.time = time;
  s.run_start = run_start;
  if (run_length > 0) {
    s.run[0] = {run_length, limits_.v_max};
    s.run_intervals = 1;
  }
  s.pending_switches = pending_switches;
  return s;
}

WheelStates DriveTimer::wheels_of(const MotionPiece& piece, double s) const {
  const Motion& m = piece.motion;
  switch (m.mode) {
    case Mode::ackermann:
    case Mode::lateral:
      // The steer the curvature asks for, as the trajectory derives it from the path's curve.
      return robot_.inverse_kinematics(
          m.mode, 0.0, portable::atan(0.5 * m.direction * piece.course_rate * wheelbase_of(robot_, m.mode)));
    case Mode::parallel: return robot_.inverse_kinematics(m.mode, 0.0, piece.relative_course_at(s));
    case Mode::spin: return robot_.inverse_kinematics(m.mode, 0.0, 0.0);
  }
  return {};
}

PieceInput DriveTimer::input_of(const MotionPiece& piece) const {
  PieceInput in;
  in.mode = piece.motion.mode;
  in.direction = piece.motion.direction;
  in.sense = piece.yaw_rate >= 0 ? 1 : -1;
  in.start_course = piece.relative_course_at(0.0);
  in.end_course = piece.relative_course_at(piece.length());
  // Constant curvature: an ackermann or lateral piece's wheels keep their angles, a spin's too; a parallel arc's
  // all turn with the course, at |κ| rad per metre.
  in.cap = piece.motion.mode == Mode::parallel ? steering_rate_cap(std::abs(piece.course_rate), limits_) : limits_.v_max;
  in.start_wheels = wheels_of(piece, 0.0);
  in.end_wheels = piece.motion.mode == Mode::parallel && piece.course_rate != 0.0 ? wheels_of(piece, piece.length())
                                                                                  : in.start_wheels;
  return in;
}

bool DriveTimer::continues(const DriveState& state, const PieceInput& input) const {
  if (state.run_intervals == 0 || state.pending_switches > 0 || input.mode != state.mode) return false;
  switch (state.mode) {
    case Mode::ackermann:
    case Mode::lateral:
      if (input.direction != state.last.direction) return false;
      break;
    case Mode::parallel:  // a turn of the travel direction by more than 90° is a cusp
      if (std::abs(angle_difference(input.start_course, state.last.end_course)) > kPi / 2) return false;
      break;
    case Mode::spin: return input.sense == state.last.sense;
  }
  return largest_wheel_turn(state.last.end_wheels, input.start_wheels) <= kAngleJump;
}

double DriveTimer::dwell(const DriveState& state, const WheelStates& next) const {
  const double turning = largest_dwell_turn(state.last.end_wheels, next) / limits_.steer_rate;
  const double switching = robot_.params().t_switch * state.pending_switches;  // already in state.time
  return std::max(switching, turning) - switching;
}

void DriveTimer::add_piece(DriveState& state, double length, const PieceInput& input) const {
  if (!(length > 0)) return;  // moves nothing: the trajectory skips it too
  if (continues(state, input)) {
    const auto n = static_cast<std::size_t>(state.run_intervals);
    RunInterval& last = state.long_run.empty() ? state.run[n - 1] : state.long_run.back();
    if (last.cap == input.cap) {
      last.length += length;
    } else if (!state.long_run.empty()) {
      state.long_run.push_back({length, input.cap});
      ++state.run_intervals;
    } else if (n == state.run.size()) {
      state.long_run.assign(state.run.begin(), state.run.end());
      state.long_run.push_back({length, input.cap});
      ++state.run_intervals;
    } else {
      state.run[n] = {length, input.cap};
      ++state.run_intervals;
    }
  } else {
    state.run_start = state.time + dwell(state, input.start_wheels);
    state.run[0] = {length, input.cap};
    state.run_intervals = 1;
    state.long_run.clear();
    state.pending_switches = 0;
  }
  state.time = state.run_start + run_time(state.intervals(), state.run_intervals, limits_.a_max);
  state.mode = input.mode;
  state.last = input;
}

void DriveTimer::add_switch(DriveState& state, Mode to) const {
  state.time += robot_.params().t_switch;
  state.run_start = state.time;
  state.run_intervals = 0;
  state.long_run.clear();
  ++state.pending_switches;
  state.mode = to;
}

double DriveTimer::finish(const DriveState& state) const {
  if (state.pending_switches == 0) return state.time;
  return state.time + dwell(state, robot_.inverse_kinematics(state.mode, 0.0, 0.0));
}

}  // namespace quadsteer
