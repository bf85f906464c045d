// A planned path: the exact motion pieces and mode switches the planner chose, and what users consume —
// segments, dense waypoints with per-wheel steering angles and speeds, and the metrics of the paper's
// Table III (cost = the extended g(n) evaluated on the returned path).
#pragma once

#include <variant>
#include <vector>

#include "quadsteer/kinematics/cost.hpp"
#include "quadsteer/kinematics/motion.hpp"
#include "quadsteer/kinematics/robot.hpp"

namespace quadsteer {

/// An inter-modal transition in place.
struct ModeSwitch {
  Pose pose;
  Mode from = Mode::ackermann;
  Mode to = Mode::ackermann;
};

using PathElement = std::variant<MotionPiece, ModeSwitch>;

struct Waypoint {
  Pose pose;
  Mode mode = Mode::ackermann;
  int direction = 1;
  double steer = 0.0;  ///< φ (ackermann, lateral), travel direction relative to the heading (parallel), 0 (spin)
  WheelStates wheels{};
  double s = 0.0;  ///< arc length travelled from the start [m]
};

/// A maximal stretch of one mode and one direction. A mode switch belongs to the segment it begins; a path
/// that ends with a switch in place (to the goal's mode) ends with a segment of length 0 for it.
struct PathSegment {
  Mode mode = Mode::ackermann;
  int direction = 1;
  double length = 0.0;
  CostTerms cost_terms;  ///< what the segment (and the switch that begins it) costs
};

struct PathMetrics {
  double length = 0.0;
  double cost = 0.0;      ///< cost_terms.total()
  CostTerms cost_terms;   ///< the sum of the segments' terms
  int switches = 0;
  int reversals = 0;  ///< changes of direction within a mode (cusps)
  /// The time to drive the path as it is, stopping at every cusp, switch and change of input, within the cost
  /// model's drive limits (kinematics/drive_time.hpp): the trajectory's raw_execution_time [s].
  double drive_time = 0.0;
};

struct Path {
  Pose start;
  Mode start_mode = Mode::ackermann;
  std::vector<PathElement> elements;
  std::vector<PathSegment> segments;
  std::vector<Waypoint> waypoints;
  PathMetrics metrics;
};

struct WaypointSpacing {
  double max_distance = 0.05;  ///< at most this much travel between waypoints [m]
  double max_turn = 0.05;      ///< and at most this much heading or course change [rad]
};

/// How many intervals make_path divides `piece` into: its waypoints are at k/n of its length, k = 1 … n. The
/// search samples every step and curve at (a multiple of) these, so a path it accepts passes the planner's own
/// check of its waypoints (plan/path_check.hpp).
int waypoint_intervals(const MotionPiece& piece, const WaypointSpacing& spacing = {});

/// The driving time of `elements` from rest at `start_mode` (PathMetrics::drive_time).
double drive_time(Mode start_mode, const std::vector<PathElement>& elements, const DriveTimer& timer);

/// Derives segments, waypoints and metrics from the elements. Wheel speeds are those at v_ref.
Path make_path(const Pose& start, Mode start_mode, std::vector<PathElement> elements, const Robot& robot,
               const CostModel& cost, const WaypointSpacing& spacing = {});

}  // namespace quadsteer
