#include "quadsteer/io/path_csv.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace quadsteer::io {

const char* const kPathCsvHeader =
    "s,x,y,theta,mode,direction,steer,fl_angle,fl_speed,fr_angle,fr_speed,rl_angle,rl_speed,rr_angle,rr_speed";

std::string exact_number(double v) {
  if (v == 0.0) return "0";  // −0 too: a CSV cell "-0" reads as a sign where there is none
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  for (const int digits : {15, 16, 17}) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

void write_path_csv(std::ostream& out, const Path& path) {
  out << kPathCsvHeader << '\n';
  for (const Waypoint& w : path.waypoints) {
    out << exact_number(w.s) << ',' << exact_number(w.pose.x) << ',' << exact_number(w.pose.y) << ','
        << exact_number(w.pose.theta) << ',' << mode_name(w.mode) << ',' << w.direction << ','
        << exact_number(w.steer);
    for (const WheelState& wheel : w.wheels) out << ',' << exact_number(wheel.angle) << ',' << exact_number(wheel.speed);
    out << '\n';
  }
}

std::string path_to_csv(const Path& path) {
  std::ostringstream out;
  write_path_csv(out, path);
  return out.str();
}

}  // namespace quadsteer::io
