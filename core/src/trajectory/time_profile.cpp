#include "quadsteer/trajectory/time_profile.hpp"

#include <algorithm>
#include <cmath>

namespace quadsteer::trajectory {

namespace {

/// Wheel angles closer than this across a node count as continuous there [rad]: a smoothed stretch meets a kept raw
/// piece with its wheel angles equal to about 1e-8 rad, not worth a stop.
constexpr double kAngleJump = 1e-6;

void place_nodes(const DriveSegment& segment, const Robot& robot, SpeedProfile& p) {
  if (segment.translates()) {
    const CurvatureCurve& c = segment.curve;
    for (int j = 0; j <= c.interval_count(); ++j) {
      p.s.push_back(c.knot(j));
      if (j < c.interval_count()) p.interval.push_back(j);
    }
    return;
  }
  p.s = {0.0, segment.length(robot)};  // a spin's wheels keep their angles: one interval
  p.interval = {0};
}

/// The speed cap at each node (0 at the ends and at stops), and the dwell at each stop.
std::vector<double> node_caps(const DriveSegment& segment, const Robot& robot, const MotionLimits& limits,
                              SpeedProfile& p, std::vector<double>& interval_cap) {
  const int n = p.intervals();
  interval_cap.assign(static_cast<std::size_t>(n), limits.v_max);
  p.slope.assign(static_cast<std::size_t>(n), 0.0);
  for (int k = 0; k < n && segment.translates(); ++k) {
    const double slope = max_wheel_angle_slope(segment, robot, p.interval[static_cast<std::size_t>(k)]);
    p.slope[static_cast<std::size_t>(k)] = slope;
    interval_cap[static_cast<std::size_t>(k)] = steering_rate_cap(slope, limits);
  }
  std::vector<double> cap(static_cast<std::size_t>(n) + 1, 0.0);
  p.dwell.assign(static_cast<std::size_t>(n) + 1, 0.0);
  for (int k = 1; k < n; ++k) {
    cap[static_cast<std::size_t>(k)] = std::min(interval_cap[static_cast<std::size_t>(k) - 1], interval_cap[static_cast<std::size_t>(k)]);
    if (!segment.translates()) continue;
    const CurveInterval& before = segment.curve.intervals()[static_cast<std::size_t>(p.interval[static_cast<std::size_t>(k) - 1])];
    const CurveInterval& after = segment.curve.intervals()[static_cast<std::size_t>(p.interval[static_cast<std::size_t>(k)])];
    if (before.k1 == after.k0 && after.course_jump == 0.0) continue;  // the wheels' input is continuous here
    const double s = p.s[static_cast<std::size_t>(k)];
    const double turn = largest_dwell_turn(wheels_at(segment, robot, s, p.interval[static_cast<std::size_t>(k) - 1], 0.0),
                                           wheels_at(segment, robot, s, p.interval[static_cast<std::size_t>(k)], 0.0));
    if (turn > kAngleJump) {  // a steer step: stop and turn the wheels at rest
      cap[static_cast<std::size_t>(k)] = 0.0;
      p.dwell[static_cast<std::size_t>(k)] = turn / limits.steer_rate;
    }
  }
  return cap;
}

}  // namespace

namespace {

/// The three phases of node interval k: accelerate from v[k] to top[k], cruise, brake to v[k+1].
struct Phases {
  double v0, top, v1, a;
  double t1, d1, t2, d2, t3;
};

Phases phases_of(const SpeedProfile& p, int k) {
  const auto i = static_cast<std::size_t>(k);
  Phases ph{p.v[i], p.top[i], p.v[i + 1], p.a_max, 0, 0, 0, 0, 0};
  const double ds = p.s[i + 1] - p.s[i];
  ph.t1 = (ph.top - ph.v0) / ph.a;
  ph.d1 = (ph.top * ph.top - ph.v0 * ph.v0) / (2 * ph.a);
  ph.t3 = (ph.top - ph.v1) / ph.a;
  const double d3 = (ph.top * ph.top - ph.v1 * ph.v1) / (2 * ph.a);
  ph.d2 = std::max(0.0, ds - ph.d1 - d3);
  ph.t2 = ph.top > 0 ? ph.d2 / ph.top : 0.0;
  return ph;
}

}  // namespace

SpeedProfile speed_profile(const DriveSegment& segment, const Robot& robot, const MotionLimits& limits) {
  SpeedProfile p;
  p.a_max = limits.a_max;
  place_nodes(segment, robot, p);
  const int n = p.intervals();
  std::vector<double> interval_cap;
  p.v = node_caps(segment, robot, limits, p, interval_cap);
  // Forward: accelerate at most a_max; backward: brake at most a_max.
  for (int k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    p.v[i + 1] = std::min(p.v[i + 1], std::sqrt(p.v[i] * p.v[i] + 2.0 * limits.a_max * (p.s[i + 1] - p.s[i])));
  }
  for (int k = n; k > 0; --k) {
    const auto i = static_cast<std::size_t>(k);
    p.v[i - 1] = std::min(p.v[i - 1], std::sqrt(p.v[i] * p.v[i] + 2.0 * limits.a_max * (p.s[i] - p.s[i - 1])));
  }
  p.arrive.assign(static_cast<std::size_t>(n) + 1, 0.0);
  p.top.assign(static_cast<std::size_t>(n), 0.0);
  for (int k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    // Where accelerating from v[k] meets braking to v[k+1], unless the cap comes first.
    const double meet = 0.5 * (p.v[i] * p.v[i] + p.v[i + 1] * p.v[i + 1]) + limits.a_max * (p.s[i + 1] - p.s[i]);
    p.top[i] = std::max({std::min(interval_cap[i], std::sqrt(meet)), p.v[i], p.v[i + 1]});
    const Phases ph = phases_of(p, k);
    p.arrive[i + 1] = p.depart(k) + ph.t1 + ph.t2 + ph.t3;
  }
  return p;
}

ProfileState profile_state(const SpeedProfile& p, double t) {
  ProfileState st;
  const int n = p.intervals();
  if (n <= 0) return st;
  // A time within rounding of a node's arrival is at that node: a stop's samples stand exactly at rest.
  const auto it = std::upper_bound(p.arrive.begin(), p.arrive.end(), t + 1e-12);
  const int k = std::clamp(static_cast<int>(it - p.arrive.begin()) - 1, 0, n);
  const auto i = static_cast<std::size_t>(k);
  if (k == n || t < p.depart(k) - 1e-12) {  // at a node: the end, or dwelling at a stop (to rounding)
    st.s = p.s[i];
    st.speed = p.v[i];
    st.node_interval = std::min(k, n - 1);
    st.node = k;
    st.at_rest = p.v[i] == 0.0;
    st.dwell_elapsed = std::max(0.0, t - p.arrive[i]);
    return st;
  }
  const Phases ph = phases_of(p, k);
  double tau = t - p.depart(k), s = 0.0;
  if (tau < ph.t1) {
    st.speed = ph.v0 + ph.a * tau;
    s = ph.v0 * tau + 0.5 * ph.a * tau * tau;
    st.acceleration = ph.a;
  } else if (tau < ph.t1 + ph.t2) {
    st.speed = ph.top;
    s = ph.d1 + ph.top * (tau - ph.t1);
  } else {
    tau = std::min(tau - ph.t1 - ph.t2, ph.t3);
    st.speed = ph.top - ph.a * tau;
    s = ph.d1 + ph.d2 + ph.top * tau - 0.5 * ph.a * tau * tau;
    st.acceleration = tau < ph.t3 ? -ph.a : 0.0;
  }
  st.speed = std::clamp(st.speed, 0.0, ph.top);
  st.s = std::clamp(p.s[i] + s, p.s[i], p.s[i + 1]);
  st.node_interval = k;
  return st;
}

double time_at_distance(const SpeedProfile& p, double s) {
  const int n = p.intervals();
  if (n <= 0) return 0.0;
  const auto it = std::upper_bound(p.s.begin(), p.s.end(), s);
  const int k = std::clamp(static_cast<int>(it - p.s.begin()) - 1, 0, n - 1);
  const auto i = static_cast<std::size_t>(k);
  const Phases ph = phases_of(p, k);
  double d = std::clamp(s - p.s[i], 0.0, p.s[i + 1] - p.s[i]), tau = 0.0;
  // d = v₀τ + aτ²/2 (and its mirror when braking), solved without cancellation.
  const auto rising = [](double v0, double a, double dist) {
    const double root = std::sqrt(std::max(0.0, v0 * v0 + 2.0 * a * dist));
    return v0 + root > 0 ? 2.0 * dist / (v0 + root) : 0.0;
  };
  if (d <= ph.d1) {
    tau = rising(ph.v0, ph.a, d);
  } else if (d <= ph.d1 + ph.d2) {
    tau = ph.t1 + (d - ph.d1) / ph.top;
  } else {
    // Braking from top: the time left to reach v1 at the node, mirrored.
    const double remaining = std::max(0.0, p.s[i + 1] - p.s[i] - d);
    tau = ph.t1 + ph.t2 + ph.t3 - rising(ph.v1, ph.a, remaining);
  }
  return std::min(p.depart(k) + std::max(0.0, tau), p.arrive[i + 1]);
}

}  // namespace quadsteer::trajectory
