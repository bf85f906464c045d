#include "quadsteer/trajectory/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "quadsteer/common/deadline.hpp"
#include "quadsteer/common/limits.hpp"
#include "quadsteer/trajectory/clearance.hpp"

namespace quadsteer::trajectory {

namespace {

using Angles = std::array<double, 4>;
using Flips = std::array<bool, 4>;

/// Poses for the clearance metric: every ≤ 0.05 m of travel and ≤ 0.05 rad of turning.
constexpr double kClearanceSpacing = 0.05;

Angles physical(const WheelStates& ik, const Flips& flipped) {
  Angles out{};
  for (int i = 0; i < 4; ++i) out[i] = normalize_angle(ik[i].angle + (flipped[i] ? kPi : 0.0));
  return out;
}

/// Each wheel's turn (modulo π) from `from` to the inverse kinematics' `target`, and whether it then stands
/// half a turn from the target's angle. A quarter turn either way takes the same time: then the wheel turns to the
/// target's own angle, not half a turn from it (so that a switch to lateral and back leaves every wheel as the
/// inverse kinematics has it, turning the same way, rather than some at ±180° by rounding). The dwell allows the
/// longer way at a tie (dwell_turn), so that its length does not depend on which way the wheel turns.
void plan_turn(const Angles& from, const WheelStates& target, Angles& turn, Flips& flipped) {
  for (int i = 0; i < 4; ++i) {
    turn[i] = wheel_turn(from[i], target[i].angle);
    if (std::abs(std::abs(turn[i]) - kPi / 2) < kQuarterTurnTie) turn[i] = angle_difference(target[i].angle, from[i]);
    flipped[i] = std::abs(angle_difference(from[i] + turn[i], target[i].angle)) > kPi / 2;
  }
}

double largest(const Angles& turn) {
  double m = 0.0;
  for (const double d : turn) m = std::max(m, std::abs(d));
  return m;
}

double max_curvature_of(const DriveSegment& d) {
  double m = 0.0;
  if (d.translates())
    for (const CurveInterval& in : d.curve.intervals()) m = std::max({m, std::abs(in.k0), std::abs(in.k1)});
  return m;
}

/// How far the heading turns along a segment (in parallel it never does) [rad].
double heading_turn(const DriveSegment& d) {
  if (!d.translates()) return std::abs(d.yaw);
  if (d.mode == Mode::parallel) return 0.0;
  double turn = 0.0;
  for (const CurveInterval& in : d.curve.intervals()) turn += 0.5 * std::abs(in.k0 + in.k1) * in.length;
  return turn;
}

/// The chosen form of each segment and its profile, before the timeline is laid out.
struct Form {
  DriveSegment drive;
  SpeedProfile profile;
  SmoothingStatus smoothing = SmoothingStatus::not_needed;
  double raw_duration = 0.0;
};

/// Lays `forms` out in time from the start at rest: the dwell before each, its stretches and wheel flips, and a final
/// in-place segment for switches at the goal.
std::vector<TrajectorySegment> lay_out(const std::vector<Form>& forms, const SegmentedPath& split, const Robot& robot,
                                       const MotionLimits& limits) {
  std::vector<TrajectorySegment> out;
  const double t_switch = robot.params().t_switch;
  Angles wheels = physical(robot.inverse_kinematics(split.start_mode, 0.0, 0.0), {});
  Mode mode = split.start_mode;
  double t = 0.0, distance = 0.0;
  const auto dwell_towards = [&](TrajectorySegment& seg, const WheelStates& target, int switches, Flips& flipped) {
    seg.start_time = t;
    seg.dwell_from = wheels;
    plan_turn(wheels, target, seg.dwell_turn, flipped);
    WheelStates from{};
    for (int i = 0; i < 4; ++i) from[i].angle = wheels[i];
    seg.dwell = std::max(t_switch * switches, largest_dwell_turn(from, target) / limits.steer_rate);
  };
  for (const Form& form : forms) {
    TrajectorySegment seg;
    seg.drive = form.drive;
    seg.smoothing = form.smoothing;
    seg.profile = form.profile;
    seg.raw_duration = form.raw_duration;
    seg.mode_before = mode;
    seg.distance_before = distance;
    seg.length = seg.drive.translates() ? seg.drive.curve.length() : 0.0;
    seg.max_curvature = max_curvature_of(seg.drive);
    seg.curvature_limit = robot.max_curvature(seg.drive.mode);
    const SpeedProfile& p = seg.profile;
    const int first_interval = p.interval.empty() ? 0 : p.interval.front();
    Flips flipped{};
    dwell_towards(seg, wheels_at(seg.drive, robot, 0.0, first_interval, 0.0), seg.drive.switches_before, flipped);
    seg.stretch_start.push_back(0);
    seg.flipped.push_back(flipped);
    // Internal stops: the wheels turn at rest from the incoming input's angles to the outgoing one's.
    for (int k = 1; k < p.intervals(); ++k) {
      if (p.dwell[static_cast<std::size_t>(k)] <= 0) continue;
      const double s = p.s[static_cast<std::size_t>(k)];
      const Angles before = physical(wheels_at(seg.drive, robot, s, p.interval[static_cast<std::size_t>(k) - 1], 0.0), flipped);
      Angles turn{};
      plan_turn(before, wheels_at(seg.drive, robot, s, p.interval[static_cast<std::size_t>(k)], 0.0), turn, flipped);
      seg.stretch_start.push_back(k);
      seg.flipped.push_back(flipped);
    }
    const int last_interval = p.interval.empty() ? 0 : p.interval.back();
    wheels = physical(wheels_at(seg.drive, robot, seg.drive.length(robot), last_interval, 0.0), flipped);
    seg.end_time = seg.depart_time() + p.duration();
    t = seg.end_time;
    distance += seg.length;
    mode = seg.drive.mode;
    out.push_back(std::move(seg));
  }
  if (split.final_switches > 0) {  // switches in place at the goal, to the goal's mode
    TrajectorySegment seg;
    seg.in_place = true;
    seg.smoothing = SmoothingStatus::not_needed;
    seg.mode_before = mode;
    seg.distance_before = distance;
    seg.drive.mode = split.end_mode;
    seg.drive.switches_before = split.final_switches;
    seg.drive.start_pose = seg.drive.end_pose = split.end_pose;
    seg.drive.yaw = 0.0;
    seg.curvature_limit = robot.max_curvature(split.end_mode);
    Flips flipped{};
    dwell_towards(seg, robot.inverse_kinematics(split.end_mode, 0.0, 0.0), split.final_switches, flipped);
    seg.stretch_start.push_back(0);
    seg.flipped.push_back(flipped);
    seg.end_time = seg.depart_time();
    out.push_back(std::move(seg));
  }
  return out;
}

double end_time(const std::vector<TrajectorySegment>& segments) {
  return segments.empty() ? 0.0 : segments.back().end_time;
}

/// The raw form of every segment, and where smoothing helps (and `smooth` is set) its smoothed form.
struct Forms {
  std::vector<Form> raw, chosen;
};

Forms choose_forms(const SegmentedPath& split, const World& world, const TrajectoryOptions& options,
                   const MotionLimits& limits) {
  const Robot& robot = world.robot();
  Forms forms;
  for (const DriveSegment& segment : split.segments) {
    Form raw;
    raw.drive = segment;
    raw.profile = speed_profile(segment, robot, limits);
    raw.raw_duration = raw.profile.duration();
    Form chosen = raw;
    if (has_steer_steps(segment, robot)) {
      raw.smoothing = chosen.smoothing = SmoothingStatus::disabled;
      if (options.smooth) {
        const std::optional<DriveSegment> smoothed = smooth_segment(segment, world, options.smoothing, chosen.smoothing);
        if (smoothed) {
          SpeedProfile profile = speed_profile(*smoothed, robot, limits);
          if (profile.duration() <= raw.raw_duration) {
            chosen.drive = *smoothed;
            chosen.profile = std::move(profile);
          } else {
            chosen.smoothing = SmoothingStatus::slower;
          }
        }
      }
    }
    forms.raw.push_back(std::move(raw));
    forms.chosen.push_back(std::move(chosen));
  }
  return forms;
}

/// Which stretch of a segment node interval k belongs to.
int stretch_of(const TrajectorySegment& seg, int k) {
  const auto it = std::upper_bound(seg.stretch_start.begin(), seg.stretch_start.end(), k);
  return std::max(0, static_cast<int>(it - seg.stretch_start.begin()) - 1);
}

/// Wheels turning at rest from `from` by `turn` at the steering rate, `elapsed` seconds after they began.
void turning_wheels(const Angles& from, const Angles& turn, double elapsed, double rate,
                    std::array<WheelSample, 4>& wheels) {
  for (int i = 0; i < 4; ++i) {
    const double done = std::min(std::abs(turn[i]), rate * elapsed);
    const double sign = turn[i] >= 0 ? 1.0 : -1.0;
    wheels[i] = {normalize_angle(from[i] + sign * done), done < std::abs(turn[i]) ? sign * rate : 0.0, 0.0};
  }
}

/// The body twist and the wheels while driving at distance s of node interval k at `speed`: angles, speeds, and each
/// angle's rate from its slope along the segment. Returns the steer input.
double driving_state(const TrajectorySegment& seg, const Robot& robot, double s, int k, double speed, BodyTwist& twist,
                   std::array<WheelSample, 4>& wheels) {
  const SpeedProfile& p = seg.profile;
  const int interval = p.interval[static_cast<std::size_t>(k)];
  const Flips& flipped = seg.flipped[static_cast<std::size_t>(stretch_of(seg, k))];
  const double steer = seg.drive.translates() ? steer_at(seg.drive, robot, s, interval) : 0.0;
  const double v = commanded_speed(seg.drive, speed);
  twist = robot.commanded_twist(seg.drive.mode, v, steer);
  const WheelStates ik = robot.inverse_kinematics(seg.drive.mode, v, steer);
  const std::array<double, 4> slopes = wheel_angle_slopes(seg.drive, robot, s, interval);
  const Angles angles = physical(ik, flipped);
  for (int i = 0; i < 4; ++i)
    wheels[i] = {angles[i], slopes[i] * speed, flipped[i] ? -ik[i].speed : ik[i].speed};
  return steer;
}

TrajectorySample sample_in(const TrajectorySegment& seg, const Robot& robot, const MotionLimits& limits, double t) {
  TrajectorySample out;
  out.t = t;
  out.mode = seg.drive.mode;
  out.direction = seg.drive.direction;
  out.s = seg.distance_before;
  const bool switching = seg.drive.switches_before > 0;
  if (seg.in_place || t < seg.depart_time()) {
    out.pose = seg.drive.start_pose;
    out.phase = switching ? Phase::switch_mode : Phase::steer;
    turning_wheels(seg.dwell_from, seg.dwell_turn, t - seg.start_time, limits.steer_rate, out.wheels);
    return out;
  }
  const SpeedProfile& p = seg.profile;
  // At the segment's end exactly the end node's state, not the last instant of braking before it.
  const ProfileState st = profile_state(p, t >= seg.end_time ? p.duration() : std::min(t - seg.depart_time(), p.duration()));
  const int k = st.node_interval;
  const int interval = p.interval[static_cast<std::size_t>(k)];
  out.pose = pose_at(seg.drive, robot, st.s, interval);
  out.s += seg.drive.translates() ? st.s : 0.0;
  const int stop = stretch_of(seg, k);
  if (st.at_rest && st.node == k && stop > 0 && seg.stretch_start[static_cast<std::size_t>(stop)] == k &&
      st.dwell_elapsed < p.dwell[static_cast<std::size_t>(k)]) {
    // Dwelling at a raw steer step: the wheels turn from the incoming input's angles to the outgoing one's.
    out.phase = Phase::steer;
    const Angles before = physical(wheels_at(seg.drive, robot, st.s, p.interval[static_cast<std::size_t>(k) - 1], 0.0),
                                   seg.flipped[static_cast<std::size_t>(stop) - 1]);
    Angles turn{};
    Flips unused{};
    plan_turn(before, wheels_at(seg.drive, robot, st.s, interval, 0.0), turn, unused);
    turning_wheels(before, turn, st.dwell_elapsed, limits.steer_rate, out.wheels);
    return out;
  }
  out.phase = Phase::drive;
  out.speed = seg.drive.translates() ? seg.drive.direction * st.speed : 0.0;
  out.acceleration = st.acceleration;
  out.steer = driving_state(seg, robot, st.s, k, st.speed, out.twist, out.wheels);
  return out;
}

/// Sample times: every period, and every boundary of a dwell, a stop or a segment. Of two times closer than a
/// nanosecond one is kept, the boundary rather than the periodic one, so that a sample stands exactly at every cusp and
/// switch.
std::vector<double> sample_times(const std::vector<TrajectorySegment>& segments, double period) {
  const double total = end_time(segments);
  std::vector<std::pair<double, bool>> times;  // (t, is a boundary)
  const int n = saturating_int(std::floor(total / period + 1e-9));
  for (int k = 0; k <= n; ++k) times.emplace_back(k * period, false);
  for (const TrajectorySegment& seg : segments) {
    times.emplace_back(seg.start_time, true);
    times.emplace_back(seg.depart_time(), true);
    for (std::size_t i = 1; i < seg.stretch_start.size(); ++i) {
      const int node = seg.stretch_start[i];
      times.emplace_back(seg.depart_time() + seg.profile.arrive[static_cast<std::size_t>(node)], true);
      times.emplace_back(seg.depart_time() + seg.profile.depart(node), true);
    }
    times.emplace_back(seg.end_time, true);
  }
  std::sort(times.begin(), times.end());
  std::vector<std::pair<double, bool>> kept;
  for (const auto& t : times) {
    if (t.first < 0 || t.first > total) continue;
    if (!kept.empty() && t.first - kept.back().first <= 1e-9) {
      if (t.second && !kept.back().second) kept.back() = t;
      continue;
    }
    kept.push_back(t);
  }
  std::vector<double> out;
  for (const auto& t : kept) out.push_back(t.first);
  return out;
}

/// Clearance metric: the exact footprint clearance minimised over poses every ≤ 5 cm and ≤ 0.05 rad of the trajectory.
void measure_clearance(const std::vector<TrajectorySegment>& segments, const Robot& robot,
                       const FootprintChecker& footprint, TrajectoryMetrics& m) {
  std::vector<TimedPose> poses;
  for (const TrajectorySegment& seg : segments) {
    if (seg.in_place) continue;
    const double length = seg.drive.length(robot);
    const int n = std::max(1, saturating_int(std::ceil(std::max(length, heading_turn(seg.drive)) / kClearanceSpacing)));
    for (int i = 0; i <= n; ++i) {
      const double s = length * i / n;
      poses.push_back({pose_at(seg.drive, robot, s), seg.depart_time() + time_at_distance(seg.profile, s)});
    }
  }
  if (poses.empty()) {
    m.min_clearance = footprint_clearance(footprint, segments.empty() ? Pose{} : segments.front().drive.start_pose);
    return;
  }
  const ClosestApproach closest = closest_approach(footprint, poses);
  m.min_clearance = closest.clearance;
  m.min_clearance_time = closest.t;
}

TrajectoryMetrics measure(const Trajectory& tr, double raw_time, const Robot& robot, const FootprintChecker& footprint) {
  TrajectoryMetrics m;
  m.execution_time = end_time(tr.segments);
  m.raw_execution_time = raw_time;
  for (const TrajectorySegment& seg : tr.segments) {
    m.length += seg.length;
    if (seg.smoothing == SmoothingStatus::smoothed || seg.smoothing == SmoothingStatus::partly_smoothed)
      ++m.smoothed_segments;
    bool turns = largest(seg.dwell_turn) > 0;
    const SpeedProfile& p = seg.profile;
    for (int k = 0; k < p.intervals(); ++k) {
      const auto i = static_cast<std::size_t>(k);
      const double v = p.top[i];
      m.max_speed = std::max(m.max_speed, v);
      if (v > p.v[i] || v > p.v[i + 1]) m.max_acceleration = tr.limits.a_max;  // it accelerates or brakes here
      m.max_wheel_steer_rate = std::max(m.max_wheel_steer_rate, p.slope[i] * v);
      turns = turns || p.dwell[i] > 0;
    }
    if (turns) m.max_wheel_steer_rate = std::max(m.max_wheel_steer_rate, tr.limits.steer_rate);
  }
  measure_clearance(tr.segments, robot, footprint, m);
  return m;
}

}  // namespace

std::string_view phase_name(Phase phase) {
  switch (phase) {
    case Phase::drive: return "drive";
    case Phase::switch_mode: return "switch";
    case Phase::steer: return "steer";
  }
  return "";
}

MotionLimits motion_limits(const Robot& robot, const TrajectoryOptions& options) {
  return {options.v_max.value_or(robot.params().v_ref), robot.params().a_max, robot.params().max_steer_rate};
}

namespace {

/// The options as the scenario reader accepts them (common/limits.hpp): a knot spacing of 1e-6 m would take minutes.
void require_accepted(const TrajectoryOptions& options) {
  using namespace limits;
  if (options.v_max) require("trajectory.v_max", *options.v_max, kSpeed);
  require("trajectory.sample_period", options.sample_period, kSamplePeriod);
  require("trajectory.smoothing_length", options.smoothing.smoothing_length, kSmoothingLength);
  require("trajectory.knot_spacing", options.smoothing.knot_spacing, kKnotSpacing);
  require("trajectory.free_clearance", options.smoothing.free_clearance, kFreeClearance);
}

}  // namespace

Trajectory make_trajectory(const Path& path, const World& world, const TrajectoryOptions& options) {
  return make_trajectory(path, world, options, world.footprint());
}

Trajectory make_trajectory(const Path& path, const World& world, const TrajectoryOptions& options,
                           const FootprintChecker& measured_against) {
  require_accepted(options);
  const Clock::time_point started = Clock::now();
  const Robot& robot = world.robot();
  Trajectory tr;
  tr.limits = motion_limits(robot, options);
  tr.requested_sample_period = options.sample_period;
  tr.start = path.start;
  tr.start_mode = path.start_mode;
  const SegmentedPath split = split_into_segments(path);

  Forms forms = choose_forms(split, world, options, tr.limits);
  std::vector<TrajectorySegment> raw = lay_out(forms.raw, split, robot, tr.limits);
  const double raw_time = end_time(raw);
  tr.segments = lay_out(forms.chosen, split, robot, tr.limits);
  if (end_time(tr.segments) > raw_time) {  // a changed wheel angle at a segment end cost more than smoothing saved
    for (std::size_t i = 0; i < forms.raw.size(); ++i)
      forms.raw[i].smoothing = forms.chosen[i].smoothing == SmoothingStatus::smoothed ||
                                       forms.chosen[i].smoothing == SmoothingStatus::partly_smoothed
                                   ? SmoothingStatus::slower
                                   : forms.chosen[i].smoothing;
    tr.segments = lay_out(forms.raw, split, robot, tr.limits);
  }

  const double total = end_time(tr.segments);
  tr.sample_period = std::max(options.sample_period, total / kMaxSamples);
  for (const double t : sample_times(tr.segments, tr.sample_period)) tr.samples.push_back(sample_at(tr, robot, t));
  tr.metrics = measure(tr, raw_time, robot, measured_against);
  tr.metrics.time_ms = std::chrono::duration<double, std::milli>(Clock::now() - started).count();
  return tr;
}

TrajectorySample sample_at(const Trajectory& tr, const Robot& robot, double t) {
  if (tr.segments.empty()) {  // a path without motion: the robot stands at the start
    TrajectorySample rest;
    rest.pose = tr.start;
    rest.mode = tr.start_mode;
    const WheelStates wheels = robot.inverse_kinematics(tr.start_mode, 0.0, 0.0);
    for (int i = 0; i < 4; ++i) rest.wheels[i].angle = wheels[i].angle;
    return rest;
  }
  t = std::clamp(t, 0.0, end_time(tr.segments));
  const auto it = std::upper_bound(tr.segments.begin(), tr.segments.end(), t,
                                   [](double time, const TrajectorySegment& seg) { return time < seg.start_time; });
  const int index = std::max(0, static_cast<int>(it - tr.segments.begin()) - 1);
  TrajectorySample out = sample_in(tr.segments[static_cast<std::size_t>(index)], robot, tr.limits, t);
  out.segment = index;
  return out;
}

}  // namespace quadsteer::trajectory
