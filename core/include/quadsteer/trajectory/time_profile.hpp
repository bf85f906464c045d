// Internal header, installed because a public header includes it: not part of the stable API (docs/packaging.md).
// Time parameterization of one drive segment: the fastest speed profile along it with |v| ≤ v_max, |a| ≤ a_max,
// every wheel's steering rate ≤ φ̇max (Robot::inverse_kinematics' wheel angles, not the virtual steer), at rest
// at both ends. Where a wheel angle jumps (the raw form's steer steps) the robot stops and turns its wheels at
// rest. The classic two-pass scheme over nodes in arc length (forward with +a_max, backward with −a_max, each
// node capped by the steering-rate limit of its intervals) fixes the speed at the nodes; between two nodes the robot
// accelerates at a_max, cruises at the interval's cap and brakes at a_max (the fastest motion between those
// speeds), so the profile is time-optimal for the caps wherever the nodes fall.
#pragma once

#include <vector>

#include "quadsteer/kinematics/drive_time.hpp"
#include "quadsteer/kinematics/robot.hpp"
#include "quadsteer/trajectory/drive_segment.hpp"

namespace quadsteer::trajectory {

using quadsteer::MotionLimits;  // kinematics/drive_time.hpp: the search's time objective drives within the same

struct SpeedProfile {
  std::vector<double> s;         ///< nodes, in the segment's length (DriveSegment::length)
  std::vector<int> interval;     ///< the curve interval holding node interval [k, k+1] (0 in spin)
  std::vector<double> v;         ///< speed at each node, ≥ 0
  std::vector<double> arrive;    ///< time of arrival at node k, from the segment's start
  std::vector<double> dwell;     ///< time at rest at node k turning the wheels, before leaving (stops only)
  std::vector<double> slope;     ///< max |dφ_i/ds| of node interval k over the four wheels [rad/m]
  std::vector<double> top;       ///< the highest speed reached in node interval k (its cruise speed)
  double a_max = 0.0;

  int intervals() const { return static_cast<int>(s.size()) - 1; }
  double depart(int k) const { return arrive[static_cast<std::size_t>(k)] + dwell[static_cast<std::size_t>(k)]; }
  double duration() const { return arrive.empty() ? 0.0 : arrive.back(); }
};

/// The profile of `segment` within `limits`.
SpeedProfile speed_profile(const DriveSegment& segment, const Robot& robot, const MotionLimits& limits);

/// Where the profile is at time t ∈ [0, duration()] after the segment's start.
struct ProfileState {
  double s = 0.0;
  double speed = 0.0;
  double acceleration = 0.0;
  int node_interval = 0;  ///< the node interval holding s (the last one at the end)
  int node = -1;          ///< the node the profile stands at (at a stop, or the end), or −1 between nodes
  bool at_rest = false;   ///< standing still at a node
  double dwell_elapsed = 0.0;  ///< how long it has dwelt there
};
ProfileState profile_state(const SpeedProfile& profile, double t);

/// When the profile first reaches distance s (its departure from the node, at a stop).
double time_at_distance(const SpeedProfile& profile, double s);

}  // namespace quadsteer::trajectory
