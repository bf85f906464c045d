#include "quadsteer/io/tracking_csv.hpp"

#include <sstream>

#include "quadsteer/io/path_csv.hpp"

namespace quadsteer::io {

const char* const kTrackingCsvHeader =
    "t,x,y,theta,mode,lateral_error,longitudinal_error,heading_error,fl_commanded,fr_commanded,rl_commanded,"
    "rr_commanded,fl_actual,fr_actual,rl_actual,rr_actual";

void write_tracking_csv(std::ostream& out, const tracking::TrackingResult& result) {
  out << kTrackingCsvHeader << '\n';
  for (const tracking::TrackingSample& x : result.samples) {
    out << exact_number(x.t) << ',' << exact_number(x.pose.x) << ',' << exact_number(x.pose.y) << ',' << exact_number(x.pose.theta) << ','
        << mode_name(x.mode) << ',' << exact_number(x.error.lateral) << ',' << exact_number(x.error.longitudinal) << ','
        << exact_number(x.error.heading);
    for (const double a : x.commanded) out << ',' << exact_number(a);
    for (const double a : x.actual) out << ',' << exact_number(a);
    out << '\n';
  }
}

std::string tracking_to_csv(const tracking::TrackingResult& result) {
  std::ostringstream out;
  write_tracking_csv(out, result);
  return out.str();
}

}  // namespace quadsteer::io
