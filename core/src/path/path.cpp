#include "quadsteer/path/path.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace quadsteer {

namespace {

double commanded_speed(const MotionPiece& piece, double v_ref) {
  if (piece.motion.mode == Mode::spin) return piece.yaw_rate >= 0 ? v_ref : -v_ref;
  return piece.motion.direction * v_ref;
}

Waypoint waypoint_on(const MotionPiece& piece, double s, double path_s, const Robot& robot) {
  Waypoint w;
  w.pose = piece.pose_at(s);
  w.mode = piece.motion.mode;
  w.direction = piece.motion.direction;
  w.steer = piece.relative_course_at(s);
  w.wheels = robot.inverse_kinematics(w.mode, commanded_speed(piece, robot.params().v_ref), w.steer);
  w.s = path_s + s;
  return w;
}

}  // namespace

int waypoint_intervals(const MotionPiece& piece, const WaypointSpacing& spacing) {
  const double rate = std::max(std::abs(piece.yaw_rate), std::abs(piece.course_rate));
  const double step = rate > 0 ? std::min(spacing.max_distance, spacing.max_turn / rate) : spacing.max_distance;
  return saturating_int(std::ceil(piece.length() / step - 1e-9), 1);
}

namespace {

/// Starts a new segment for `m` after a switch or a change of mode or direction; otherwise extends the last.
void add_segment(std::vector<PathSegment>& segments, const Motion& m, bool after_switch) {
  if (!segments.empty() && !after_switch && segments.back().mode == m.mode &&
      segments.back().direction == m.direction) {
    segments.back().length += m.length;
  } else {
    segments.push_back({m.mode, m.direction, m.length, {}});
  }
}

}  // namespace

double drive_time(Mode start_mode, const std::vector<PathElement>& elements, const DriveTimer& timer) {
  DriveState state = timer.start(start_mode);
  for (const PathElement& element : elements) {
    if (const auto* sw = std::get_if<ModeSwitch>(&element)) timer.add_switch(state, sw->to);
    else timer.add_piece(state, std::get<MotionPiece>(element));
  }
  return timer.finish(state);
}

Path make_path(const Pose& start, Mode start_mode, std::vector<PathElement> elements, const Robot& robot,
               const CostModel& cost, const WaypointSpacing& spacing) {
  Path path;
  path.start = start;
  path.start_mode = start_mode;
  path.elements = std::move(elements);

  Waypoint at_rest;  // the robot standing at the start, wheels straight for its mode
  at_rest.pose = start;
  at_rest.mode = start_mode;
  at_rest.wheels = robot.inverse_kinematics(start_mode, 0.0, 0.0);
  path.waypoints.push_back(at_rest);

  std::optional<Motion> previous;  // the last motion in the current mode; reset by a switch
  bool moved = false, pending_switch = false;
  CostTerms switch_terms;  // the pending switch's cost, for the segment it begins
  for (const PathElement& element : path.elements) {
    if (const auto* sw = std::get_if<ModeSwitch>(&element)) {
      if (pending_switch) {  // two switches in a row: the first begins an empty segment of its own
        path.segments.push_back({at_rest.mode, 1, 0.0, switch_terms});
        switch_terms = {};
      }
      switch_terms.mode_switch += cost.switch_cost(!moved);
      path.metrics.switches += 1;
      previous.reset();
      at_rest = path.waypoints.back();
      at_rest.mode = sw->to;
      at_rest.steer = 0.0;
      at_rest.wheels = robot.inverse_kinematics(sw->to, 0.0, 0.0);
      pending_switch = true;
      continue;
    }
    const MotionPiece& piece = std::get<MotionPiece>(element);
    if (previous && previous->direction != piece.motion.direction && piece.motion.mode != Mode::spin)
      path.metrics.reversals += 1;
    add_segment(path.segments, piece.motion, pending_switch);
    path.segments.back().cost_terms += switch_terms;
    path.segments.back().cost_terms += cost.piece_terms(piece, previous);
    switch_terms = {};

    // The piece's first waypoint stands where the path is: after a switch it is the second waypoint of
    // the switch pair; otherwise it replaces the previous end, showing the new input from there on.
    const double travelled = path.metrics.length;
    const int n = waypoint_intervals(piece, spacing);
    for (int k = 0; k < n; ++k) {
      const Waypoint w = waypoint_on(piece, piece.length() * k / n, travelled, robot);
      if (k == 0 && !pending_switch) path.waypoints.back() = w;
      else path.waypoints.push_back(w);
    }
    path.waypoints.push_back(waypoint_on(piece, piece.length(), travelled, robot));
    path.metrics.length += piece.length();
    previous = piece.motion;
    moved = moved || piece.length() > 0;
    pending_switch = false;
  }
  if (pending_switch) {  // the path ends with a switch in place
    path.segments.push_back({at_rest.mode, 1, 0.0, switch_terms});
    path.waypoints.push_back(at_rest);
  }
  for (const PathSegment& segment : path.segments) path.metrics.cost_terms += segment.cost_terms;
  path.metrics.cost = path.metrics.cost_terms.total();
  path.metrics.drive_time = drive_time(start_mode, path.elements, DriveTimer(robot, cost.drive_limits()));
  return path;
}

}  // namespace quadsteer
