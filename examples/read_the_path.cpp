// docs/cpp-api.md, "Read the path": segments, waypoints with their wheel states, metrics, the search reports and the
// trajectory back-end, on a straight drive (whose every number is known in closed form) and on a U-turn with a mode
// switch (whose wheel states are checked against rigid-body kinematics). A failed check exits 1 with a message.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <string>

#include "quadsteer/plan/planner.hpp"
#include "quadsteer/trajectory/trajectory.hpp"

#include "check.hpp"

using namespace quadsteer;

namespace {

using example::check;

bool near(double a, double b, double tolerance = 1e-9) { return std::abs(a - b) <= tolerance; }

/// The body twist (vx, vy [m/s], ω [rad/s]) of a mode at input φ and signed speed v, from the paper's kinematics
/// written out here: ackermann drives forward turning at κ = 2·tan φ / L (radius L / (2·tan φ)); lateral drives to
/// the right at v, turning at 2·tan φ / W; parallel translates along φ without turning.
BodyTwist twist_of(const RobotParams& r, Mode mode, double v, double phi) {
  switch (mode) {
    case Mode::ackermann: return {v, 0.0, v * 2.0 * std::tan(phi) / r.wheelbase};
    case Mode::lateral: return {0.0, -v, v * 2.0 * std::tan(phi) / r.track};
    case Mode::parallel: return {v * std::cos(phi), v * std::sin(phi), 0.0};
    case Mode::spin: break;
  }
  check(false, "no spin in this example");
  return {};
}

/// Each wheel's velocity, speed·(cos angle, sin angle) in the body frame, is the rigid body's velocity at the wheel:
/// (vx − ω·y_i, vy + ω·x_i), wheel i at (±L/2, ±W/2). This holds whichever way a wheel is folded (angle + π with
/// the speed negated is the same wheel motion).
void check_wheels(const Waypoint& w, const RobotParams& r) {
  bool at_rest = true;
  for (const WheelState& s : w.wheels) at_rest = at_rest && s.speed == 0.0;
  if (at_rest) return;  // the start of a path that begins with a switch: no motion to compare with
  const BodyTwist t = twist_of(r, w.mode, w.direction * r.v_ref, w.steer);
  const double xs[4] = {r.wheelbase / 2, r.wheelbase / 2, -r.wheelbase / 2, -r.wheelbase / 2};
  const double ys[4] = {r.track / 2, -r.track / 2, r.track / 2, -r.track / 2};
  for (int i = 0; i < 4; ++i) {
    const double vx = t.vx - t.omega * ys[i], vy = t.vy + t.omega * xs[i];
    const WheelState& s = w.wheels[i];
    check(near(s.speed * std::cos(s.angle), vx, 1e-9) && near(s.speed * std::sin(s.angle), vy, 1e-9),
          "wheel " + std::to_string(i) + " at s = " + std::to_string(w.s) + " m against the rigid-body velocity");
  }
}

/// What every path must satisfy, computed from the parts the path is made of.
void check_consistent(const Path& path, const RobotParams& robot) {
  const PathMetrics& m = path.metrics;
  double length = 0.0;
  CostTerms terms;
  for (const PathSegment& seg : path.segments) {
    length += seg.length;
    terms += seg.cost_terms;
  }
  check(near(length, m.length), "the segments' lengths add up to metrics.length");
  check(near(terms.total(), m.cost) && m.cost == m.cost_terms.total(), "the segments' costs add up to metrics.cost");
  int switches = 0, reversals = 0;
  for (std::size_t i = 1; i < path.waypoints.size(); ++i) {
    const Waypoint &a = path.waypoints[i - 1], &b = path.waypoints[i];
    check(b.s >= a.s, "s never decreases");
    check(std::hypot(b.pose.x - a.pose.x, b.pose.y - a.pose.y) <= 0.05 + 1e-9, "waypoints at most 5 cm apart");
    if (a.mode != b.mode) ++switches;
  }
  for (std::size_t i = 1; i < path.segments.size(); ++i)
    if (path.segments[i].mode == path.segments[i - 1].mode) ++reversals;  // same mode, new segment: a cusp
  check(switches == m.switches, "metrics.switches counts the mode changes between waypoints");
  check(reversals == m.reversals, "metrics.reversals counts the cusps");
  check(near(path.waypoints.back().s, m.length), "the last waypoint's s is the length");
  for (const Waypoint& w : path.waypoints) check_wheels(w, robot);
}

}  // namespace

int main() {
  std::cout << std::fixed << std::setprecision(2);
  const RobotParams robot;
  MapSpec map;
  map.width = 10.0;
  map.height = 6.0;
  const World world(map, robot);
  const HybridAStar planner(world, PlannerConfig{});

  // ---- A straight drive: 6 m ahead. ----------------------------------------------------------------------
  PlanRequest ahead;
  ahead.start = {1.0, 2.0, 0.0};
  ahead.goal.pose = {7.0, 2.0, 0.0};
  const PlanResult straight = planner.plan(ahead);
  check(straight.success, "plan straight ahead");
  const Path& line = straight.path;
  check(near(line.metrics.length, std::hypot(7.0 - 1.0, 2.0 - 2.0)), "length = the Euclidean distance, 6 m");
  check(near(line.metrics.cost, 6.0) && line.metrics.cost_terms.length == line.metrics.cost,
        "cost = length: no steering, reversing or switching to pay for");
  check(line.segments.size() == 1 && line.segments[0].mode == Mode::ackermann && line.segments[0].direction == 1,
        "one forward ackermann segment");
  check(line.waypoints.size() == 121, "waypoints every 5 cm: 6 m / 0.05 m + 1");
  for (const Waypoint& w : line.waypoints)
    check(w.wheels[0].angle == 0.0 && w.wheels[3].speed == robot.v_ref, "straight: wheels at 0 rad, rolling at v_ref");
  check(straight.search.converged && straight.search.stopped_by == StopCause::none, "a straight line converges");
  check_consistent(line, robot);

  // ---- A U-turn into the lane above. ---------------------------------------------------------------------
  PlanRequest request;
  request.start = {2.0, 1.5, 0.0};
  request.goal.pose = {8.0, 4.5, kPi};
  const PlanResult result = planner.plan(request);
  check(result.success, "plan the U-turn");

  // [snippet:segments]
  const Path& path = result.path;
  for (const PathSegment& seg : path.segments) {
    std::cout << mode_name(seg.mode) << (seg.direction > 0 ? " forward " : " reverse ") << seg.length << " m, cost "
              << seg.cost_terms.total() << " (switch " << seg.cost_terms.mode_switch << ", steer "
              << seg.cost_terms.steer << ")\n";
  }
  const PathMetrics& m = path.metrics;
  std::cout << "length " << m.length << " m, cost " << m.cost << " = " << m.cost_terms.length << " length + "
            << m.cost_terms.steer << " steer + " << m.cost_terms.steer_change << " steer change + "
            << m.cost_terms.mode_switch << " switch; " << m.switches << " switches, " << m.reversals
            << " reversals\n";
  // [end-snippet]

  check(path.segments.size() == 2 && m.switches == 1, "the U-turn: two segments, one switch");
  check(near(path.segments[1].cost_terms.mode_switch, 1.0),
        "C_switch = v_ref·t_switch + v_ref²/a_max = 0.5 + 0.5 after the robot has moved");
  check_consistent(path, robot);

  // [snippet:waypoints]
  for (std::size_t i = 0; i < path.waypoints.size(); i += 40) {
    const Waypoint& w = path.waypoints[i];
    std::cout << "s " << w.s << " m  (" << w.pose.x << ", " << w.pose.y << ", " << w.pose.theta << " rad) "
              << mode_name(w.mode) << " steer " << rad_to_deg(w.steer) << " deg  wheels";
    for (const WheelState& wheel : w.wheels)  // front-left, front-right, rear-left, rear-right
      std::cout << "  " << rad_to_deg(wheel.angle) << " deg " << wheel.speed << " m/s";
    std::cout << '\n';
  }
  // [end-snippet]

  // [snippet:wheels]
  // The wheel states of a mode and input, without a path: Robot::inverse_kinematics(mode, v [m/s], φ [rad]).
  const WheelStates turning = world.robot().inverse_kinematics(Mode::ackermann, 1.0, deg_to_rad(30.0));
  // [end-snippet]
  // Closed form: turning radius R = L / (2·tan φ) = 0.589 m; the front-left wheel points at atan((L/2) / (R − W/2)).
  const double R = robot.wheelbase / (2.0 * std::tan(deg_to_rad(30.0)));
  const double fl = std::atan((robot.wheelbase / 2) / (R - robot.track / 2));
  const double fr = std::atan((robot.wheelbase / 2) / (R + robot.track / 2));
  std::cout << "phi 30 deg: R " << std::setprecision(3) << R << " m, FL " << rad_to_deg(turning[0].angle)
            << " deg, FR " << rad_to_deg(turning[1].angle) << " deg, FL speed " << turning[0].speed << " m/s\n"
            << std::setprecision(2);
  check(near(turning[0].angle, fl) && near(turning[1].angle, fr), "front wheels: atan((L/2) / (R ∓ W/2))");
  check(near(turning[2].angle, -fl) && near(turning[3].angle, -fr), "rear wheels counter-steered");
  check(near(turning[0].speed, std::hypot(robot.wheelbase / 2, R - robot.track / 2) / R),
        "front-left speed: its distance to the turning centre / R");

  // [snippet:search-report]
  const SearchReport& main = result.search;  // the search over every enabled mode
  std::cout << "main search: " << main.expansions << " expansions, first path after " << main.first_expansions
            << ", stopped by " << stop_name(main.stopped_by) << (main.converged ? ", converged\n" : "\n");
  if (result.single_mode)  // the start mode alone, run beside it (PlannerConfig::single_mode_search)
    std::cout << "single-mode search: " << result.single_mode->expansions << " expansions, "
              << (result.single_mode->found ? "found a path" : "no path") << '\n';
  std::cout << "returned the " << source_name(result.source) << " path; " << result.expansions
            << " expansions in all, " << result.time_ms << " ms\n";
  // [end-snippet]

  check(result.single_mode.has_value(), "with three modes the single-mode search runs too");
  check(result.expansions == main.expansions + result.single_mode->expansions, "expansions add up");
  check(result.converged() == (main.converged && result.single_mode->converged), "converged() means both did");
  check(result.source == PathSource::search && main.found && near(main.best_cost, m.cost, 1e-6),
        "the main search's path was returned, priced by the search as the path's cost");

  // [snippet:trajectory]
  trajectory::TrajectoryOptions options;  // v_max = robot.v_ref; a sample every 0.05 s
  const trajectory::Trajectory drive = trajectory::make_trajectory(result.path, world, options);
  const trajectory::TrajectoryMetrics& tm = drive.metrics;
  std::cout << "trajectory: " << drive.samples.size() << " samples, " << tm.execution_time << " s (raw path "
            << tm.raw_execution_time << " s), top speed " << tm.max_speed << " m/s, fastest wheel turn "
            << rad_to_deg(tm.max_wheel_steer_rate) << " deg/s, clearance " << tm.min_clearance << " m\n";
  const trajectory::TrajectorySample halfway = trajectory::sample_at(drive, world.robot(), tm.execution_time / 2);
  std::cout << "at t = " << halfway.t << " s: (" << halfway.pose.x << ", " << halfway.pose.y << ") "
            << trajectory::phase_name(halfway.phase) << " at " << halfway.speed << " m/s\n";
  // [end-snippet]

  check(tm.max_speed <= robot.v_ref + 1e-9 && tm.max_acceleration <= robot.a_max + 1e-9, "within v_max and a_max");
  check(tm.max_wheel_steer_rate <= robot.max_steer_rate + 1e-9, "every wheel turns within max_steer_rate");
  const Pose end = drive.samples.back().pose;
  check(std::hypot(end.x - 8.0, end.y - 4.5) < 1e-6 && std::abs(angle_difference(end.theta, kPi)) < 1e-6,
        "the trajectory ends at the goal");
  check(tm.execution_time >= tm.length / robot.v_ref, "no faster than the length at v_max");

  // Straight ahead the time is known in closed form: accelerate at a_max to v_max, cruise, brake:
  // 6 m / 1 m/s + 1 m/s / 2 m/s² = 6.5 s.
  const trajectory::Trajectory line_drive = trajectory::make_trajectory(line, world, options);
  std::cout << "straight 6 m: " << line_drive.metrics.execution_time << " s\n";
  check(near(line_drive.metrics.execution_time, 6.0 / robot.v_ref + robot.v_ref / robot.a_max, 1e-9),
        "6 m at v_max 1 m/s with a_max 2 m/s²: 6.5 s");
  return 0;
}
