// A tracking run's samples as CSV (docs/result-format.md, "Tracking CSV"): one header line, one row per sample,
//   t,x,y,theta,mode,lateral_error,longitudinal_error,heading_error,fl_commanded,fr_commanded,rl_commanded,
//   rr_commanded,fl_actual,fr_actual,rl_actual,rr_actual
// the columns of the JSON's samples (io/tracking_json.hpp). Numbers are written with the shortest text that parses
// back to the same double, zero as 0 (never -0); angles in radians, modes by name.
#pragma once

#include <ostream>
#include <string>

#include "quadsteer/tracking/tracker.hpp"

namespace quadsteer::io {

/// The header line, without the line end.
extern const char* const kTrackingCsvHeader;

/// Writes the header and one row per sample, lines ending in '\n'.
void write_tracking_csv(std::ostream& out, const tracking::TrackingResult& result);

/// write_tracking_csv into a string.
std::string tracking_to_csv(const tracking::TrackingResult& result);

}  // namespace quadsteer::io
