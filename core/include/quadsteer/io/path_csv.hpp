// A path's waypoints as CSV (docs/result-format.md, "CSV"): one header line, one row per waypoint,
//   s,x,y,theta,mode,direction,steer,fl_angle,fl_speed,fr_angle,fr_speed,rl_angle,rl_speed,rr_angle,rr_speed
// Numbers are written with the shortest text that parses back to the same double; modes by name.
#pragma once

#include <ostream>
#include <string>

#include "quadsteer/path/path.hpp"

namespace quadsteer::io {

/// The header line, without the line end.
extern const char* const kPathCsvHeader;

/// Writes the header and one row per waypoint, lines ending in '\n'. An empty path gives the header only.
void write_path_csv(std::ostream& out, const Path& path);

/// write_path_csv into a string.
std::string path_to_csv(const Path& path);

/// Shortest decimal text (%.15g, %.16g or %.17g) that strtod reads back as exactly `v`; "0" for both zeros (a cell
/// never reads "-0"); "nan", "inf", "-inf" for non-finite values. Shared by the CSV and SVG writers.
std::string exact_number(double v);

}  // namespace quadsteer::io
