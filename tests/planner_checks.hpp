// Checks of a planned path that do not trust the planner: the exact obstacle geometry, the kinematics between
// consecutive waypoints, the goal region, and the cost re-evaluated from the dense waypoints alone.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "quadsteer/plan/planner.hpp"
#include "quadsteer/plan/scenario.hpp"
#include "quadsteer/tools/independent_check.hpp"

namespace quadsteer::testing {

/// The robot rectangle at a pose, grown by `grow` on every side, does not touch any obstacle's exact shape and
/// lies inside the map.
inline void expect_footprint_free(const Scenario& s, const Pose& p, const std::string& where, double grow = 0.0) {
  const OrientedRect rect{{p.x, p.y}, p.theta, s.robot.length / 2 + grow, s.robot.width / 2 + grow};
  for (const Vec2& c : rect.corners()) {
    ASSERT_GE(c.x(), s.map.origin.x()) << where;
    ASSERT_LE(c.x(), s.map.origin.x() + s.map.width) << where;
    ASSERT_GE(c.y(), s.map.origin.y()) << where;
    ASSERT_LE(c.y(), s.map.origin.y() + s.map.height) << where;
  }
  for (std::size_t i = 0; i < s.map.obstacles.size(); ++i)
    ASSERT_FALSE(intersects(rect, s.map.obstacles[i])) << where << " hits obstacle " << i;
}

/// Consecutive waypoints obey their mode's kinematics; a switch keeps the pose.
inline void expect_kinematically_feasible(const Path& path, const Robot& robot) {
  const auto& w = path.waypoints;
  for (std::size_t i = 1; i < w.size(); ++i) {
    const Pose& a = w[i - 1].pose;
    const Pose& b = w[i].pose;
    const double dx = b.x - a.x, dy = b.y - a.y, chord = std::hypot(dx, dy);
    const double dtheta = angle_difference(b.theta, a.theta);
    const std::string at = "waypoint " + std::to_string(i);
    if (w[i].mode != w[i - 1].mode) {  // a mode switch happens in place (to rounding of the two poses' formulas)
      EXPECT_LT(chord, 1e-12) << at;
      EXPECT_LT(std::abs(dtheta), 1e-12) << at;
      continue;
    }
    const Mode m = w[i - 1].mode;
    const double mid = a.theta + 0.5 * dtheta;  // chord direction of a circular arc
    const double along = dx * std::cos(mid) + dy * std::sin(mid);
    const double across = -dx * std::sin(mid) + dy * std::cos(mid);
    switch (m) {
      case Mode::ackermann:
      case Mode::lateral: {
        EXPECT_NEAR(m == Mode::ackermann ? across : along, 0.0, 1e-9) << at << " slips";
        const double radius = 1.0 / robot.max_curvature(m);
        EXPECT_LE(std::abs(dtheta), 2 * std::asin(std::min(1.0, chord / (2 * radius))) + 1e-9) << at << " too sharp";
        break;
      }
      case Mode::parallel: EXPECT_EQ(b.theta, a.theta) << at << " parallel turned"; break;
      case Mode::spin: EXPECT_LT(chord, 1e-12) << at << " spin moved"; break;
    }
  }
}

/// The paper's g(n) recomputed from the dense waypoints alone: each interval holds the input of its first
/// waypoint, charged per Δs of travel; junction terms where the input changes; switch costs.
inline double cost_from_waypoints(const Path& path, const Robot& robot, const CostWeights& c) {
  const auto& w = path.waypoints;
  const double ds = robot.step_length();
  double cost = 0.0;
  bool moved = false;
  int previous_interval = -1;  // index of the previous motion interval's first waypoint, in the same mode
  // A parallel curve that rolls round turns its course within its last interval too: at the end of a stretch in
  // one mode, the turn from that interval's start to the end waypoint.
  auto last_turn = [&](std::size_t end) {
    if (previous_interval < 0 || w[end].mode != Mode::parallel) return 0.0;
    return c.steer_change * std::abs(angle_difference(w[end].steer, w[previous_interval].steer));
  };
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    if (w[i + 1].mode != w[i].mode) {
      cost += last_turn(i) + robot.switch_cost(!moved);
      previous_interval = -1;
      continue;
    }
    const double len = w[i + 1].s - w[i].s;
    if (len <= 0) continue;
    const Waypoint& in = w[i];
    double per_step = 0.0;
    if (in.mode == Mode::ackermann && in.direction < 0) per_step += c.reverse;
    if (in.mode == Mode::ackermann || in.mode == Mode::lateral) per_step += c.steer * std::abs(in.steer);
    cost += len + per_step * len / ds;
    if (previous_interval >= 0) {
      const Waypoint& before = w[previous_interval];
      const double change = in.mode == Mode::parallel ? std::abs(angle_difference(in.steer, before.steer))
                                                      : std::abs(in.steer - before.steer);
      cost += c.steer_change * change;
      if (in.mode != Mode::spin && in.direction != before.direction) cost += c.direction_change;
    }
    previous_interval = static_cast<int>(i);
    moved = true;
  }
  return w.empty() ? cost : cost + last_turn(w.size() - 1);
}

/// Where a successful path must end: within 1e-6 m and 1e-6 rad of an exact goal, or inside its region.
inline void expect_ends_in_goal(const Scenario& s, const Path& path) {
  const Pose& last = path.waypoints.back().pose;
  EXPECT_LE(std::hypot(last.x - s.goal.x, last.y - s.goal.y), s.goal_tolerance.xy + 1e-6) << s.name;
  if (!s.goal_tolerance.any_heading) {
    EXPECT_LE(std::abs(angle_difference(last.theta, s.goal.theta)), s.goal_tolerance.heading + 1e-6) << s.name;
  }
  if (s.goal_mode) {
    EXPECT_EQ(path.waypoints.back().mode, *s.goal_mode) << s.name;
  }
}

inline void expect_valid_path(const Scenario& s, const PlanResult& r, const PlannerConfig& cfg) {
  ASSERT_TRUE(r.success) << s.name << ": " << reason_name(r.reason) << " " << r.message;
  const Path& path = r.path;
  ASSERT_GE(path.waypoints.size(), 1u);
  const Pose& first = path.waypoints.front().pose;
  EXPECT_NEAR(first.x, s.start.x, 1e-9);
  EXPECT_NEAR(first.y, s.start.y, 1e-9);
  EXPECT_NEAR(angle_difference(first.theta, s.start.theta), 0.0, 1e-9);
  expect_ends_in_goal(s, path);
  for (std::size_t i = 0; i < path.waypoints.size(); ++i)
    expect_footprint_free(s, path.waypoints[i].pose, s.name + " waypoint " + std::to_string(i));
  for (std::size_t i = 1; i < path.waypoints.size(); ++i) {
    const double travelled = path.waypoints[i].s - path.waypoints[i - 1].s;
    EXPECT_LE(travelled, 0.05 + 1e-9);
    EXPECT_GE(travelled, 0.0);
  }
  // Between the waypoints too: every millimetre of travel, against the exact shapes (tools/independent_check.hpp).
  EXPECT_EQ(tools::independent_check(s, path), "") << s.name;
  const Robot robot(s.robot);
  expect_kinematically_feasible(path, robot);
  // The cost from the waypoints alone, and the reported terms: each segment's sum to its part, all to the total.
  EXPECT_NEAR(cost_from_waypoints(path, robot, cfg.weights), path.metrics.cost, 1e-6) << s.name;
  const CostTerms& t = path.metrics.cost_terms;
  EXPECT_EQ(path.metrics.cost, t.length + t.reverse + t.steer + t.steer_change + t.direction_change + t.mode_switch);
  EXPECT_NEAR(t.length, path.metrics.length, 1e-9);
  // Every switch costs C_switch, except one at the start, before the robot has moved, which costs less.
  const double n = path.metrics.switches, full = robot.switch_cost(false), at_start = robot.switch_cost(true);
  EXPECT_TRUE(std::abs(t.mode_switch - n * full) < 1e-9 || (n >= 1 && std::abs(t.mode_switch - (n - 1) * full - at_start) < 1e-9))
      << t.mode_switch << " for " << n << " switches";
  CostTerms summed;
  double segment_length = 0.0;
  for (const PathSegment& seg : path.segments) {
    summed += seg.cost_terms;
    segment_length += seg.length;
    EXPECT_NEAR(seg.cost_terms.length, seg.length, 1e-9);
  }
  EXPECT_NEAR(summed.total(), path.metrics.cost, 1e-9);
  EXPECT_NEAR(segment_length, path.metrics.length, 1e-9);
  EXPECT_NEAR(path.waypoints.back().s, path.metrics.length, 1e-9);
  // The first path found is never cheaper (faster, under the time objective) than the one returned.
  EXPECT_GE(r.first_cost, (cfg.objective == Objective::time ? path.metrics.drive_time : path.metrics.cost) - 1e-9);
}

inline MapSpec empty_map(double w, double h) {
  MapSpec spec;
  spec.width = w;
  spec.height = h;
  spec.resolution = 0.05;
  return spec;
}

}  // namespace quadsteer::testing
