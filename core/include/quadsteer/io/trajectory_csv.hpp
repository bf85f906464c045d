// A trajectory's samples as CSV (docs/result-format.md, "Trajectory CSV"): one header line, one row per sample,
//   t,x,y,theta,mode,direction,phase,segment,s,v,a,vx,vy,omega,fl_angle,fl_rate,fl_speed,…,rr_angle,rr_rate,rr_speed
// Numbers are written with the shortest text that parses back to the same double; modes and phases by name.
#pragma once

#include <ostream>
#include <string>

#include "quadsteer/trajectory/trajectory.hpp"

namespace quadsteer::io {

/// The header line, without the line end.
extern const char* const kTrajectoryCsvHeader;

/// Writes the header and one row per sample, lines ending in '\n'.
void write_trajectory_csv(std::ostream& out, const trajectory::Trajectory& trajectory);

/// write_trajectory_csv into a string.
std::string trajectory_to_csv(const trajectory::Trajectory& trajectory);

}  // namespace quadsteer::io
