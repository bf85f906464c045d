#include "quadsteer/io/trajectory_csv.hpp"

#include <sstream>

#include "quadsteer/io/path_csv.hpp"

namespace quadsteer::io {

const char* const kTrajectoryCsvHeader =
    "t,x,y,theta,mode,direction,phase,segment,s,v,a,vx,vy,omega,fl_angle,fl_rate,fl_speed,fr_angle,fr_rate,fr_speed,"
    "rl_angle,rl_rate,rl_speed,rr_angle,rr_rate,rr_speed";

void write_trajectory_csv(std::ostream& out, const trajectory::Trajectory& trajectory) {
  out << kTrajectoryCsvHeader << '\n';
  for (const trajectory::TrajectorySample& x : trajectory.samples) {
    out << exact_number(x.t) << ',' << exact_number(x.pose.x) << ',' << exact_number(x.pose.y) << ','
        << exact_number(x.pose.theta) << ',' << mode_name(x.mode) << ',' << x.direction << ','
        << trajectory::phase_name(x.phase) << ',' << x.segment << ',' << exact_number(x.s) << ','
        << exact_number(x.speed) << ',' << exact_number(x.acceleration) << ',' << exact_number(x.twist.vx) << ','
        << exact_number(x.twist.vy) << ',' << exact_number(x.twist.omega);
    for (const trajectory::WheelSample& w : x.wheels)
      out << ',' << exact_number(w.angle) << ',' << exact_number(w.rate) << ',' << exact_number(w.speed);
    out << '\n';
  }
}

std::string trajectory_to_csv(const trajectory::Trajectory& trajectory) {
  std::ostringstream out;
  write_trajectory_csv(out, trajectory);
  return out.str();
}

}  // namespace quadsteer::io
