#include "quadsteer/io/tracking_csv.hpp"

#include <sstream>

#include "quadsteer/io/path_csv.hpp"

namespace quadsteer::io {

namespace {

/// exact_number, with −0 written as 0.
std::string cell(double v) { return exact_number(v == 0.0 ? 0.0 : v); }

}  // namespace

const char* const kTrackingCsvHeader =
    "t,x,y,theta,mode,lateral_error,longitudinal_error,heading_error,fl_commanded,fr_commanded,rl_commanded,"
    "rr_commanded,fl_actual,fr_actual,rl_actual,rr_actual";

void write_tracking_csv(std::ostream& out, const tracking::TrackingResult& result) {
  out << kTrackingCsvHeader << '\n';
  for (const tracking::TrackingSample& x : result.samples) {
    out << cell(x.t) << ',' << cell(x.pose.x) << ',' << cell(x.pose.y) << ',' << cell(x.pose.theta) << ','
        << mode_name(x.mode) << ',' << cell(x.error.lateral) << ',' << cell(x.error.longitudinal) << ','
        << cell(x.error.heading);
    for (const double a : x.commanded) out << ',' << cell(a);
    for (const double a : x.actual) out << ',' << cell(a);
    out << '\n';
  }
}

std::string tracking_to_csv(const tracking::TrackingResult& result) {
  std::ostringstream out;
  write_tracking_csv(out, result);
  return out.str();
}

}  // namespace quadsteer::io
