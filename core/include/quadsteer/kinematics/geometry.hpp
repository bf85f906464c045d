// Planar geometry shared by every part of quadsteer: poses, angles, 2-D vectors.
// Conventions: metres and radians, world frame x right / y up, heading θ counter-clockwise from +x.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "quadsteer/common/portable_math.hpp"

namespace quadsteer {

using Vec2 = Eigen::Vector2d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }

/// `v` as an int, saturated at [lo, hi] (NaN gives lo): converting a double outside int's range is undefined
/// behaviour, and a count or an index computed from a huge or infinite ratio must not become one.
constexpr int saturating_int(double v, int lo = -2147483647 - 1, int hi = 2147483647) {
  return v >= static_cast<double>(hi) ? hi : v > static_cast<double>(lo) ? static_cast<int>(v) : lo;
}
constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

/// Wraps an angle into (-π, π].
inline double normalize_angle(double a) {
  const double magnitude = std::fabs(a);
  if (magnitude >= kTwoPi) {
    // fmod is exact, and for 2π ≤ |a| < 4π so is |a| − 2π (Sterbenz's lemma): the same value and sign of zero
    // without the library call, which WebAssembly's libm does bit by bit.
    a = magnitude < 2.0 * kTwoPi ? std::copysign(magnitude - kTwoPi, a) : std::fmod(a, kTwoPi);
  }
  if (a <= -kPi) a += kTwoPi;
  if (a > kPi) a -= kTwoPi;
  return a;
}

/// The sine and cosine of one angle with one argument reduction, the same bits natively and in WebAssembly
/// (common/portable_math.hpp says why the C library's are not used).
inline void sin_cos(double a, double& sine, double& cosine) { portable::sin_cos(a, sine, cosine); }

/// The signed smallest rotation taking angle `from` to angle `to`, in (-π, π].
inline double angle_difference(double to, double from) { return normalize_angle(to - from); }

/// A robot configuration: position of the body centre and heading of the body's longitudinal axis.
struct Pose {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Vec2 position() const { return {x, y}; }
};

/// Whether two poses are the same within `tolerance`, in metres for the position and radians for the heading.
inline bool poses_within(const Pose& a, const Pose& b, double tolerance) {
  return portable::hypot(a.x - b.x, a.y - b.y) <= tolerance && std::abs(angle_difference(a.theta, b.theta)) <= tolerance;
}

/// Expresses `p` (world frame) in the frame of `origin`.
inline Pose to_local(const Pose& origin, const Pose& p) {
  const double dx = p.x - origin.x, dy = p.y - origin.y;
  double s, c;
  sin_cos(origin.theta, s, c);
  return {c * dx + s * dy, -s * dx + c * dy, normalize_angle(p.theta - origin.theta)};
}

/// Expresses `local` (frame of `origin`) in the world frame.
inline Pose to_world(const Pose& origin, const Pose& local) {
  double s, c;
  sin_cos(origin.theta, s, c);
  return {origin.x + c * local.x - s * local.y, origin.y + s * local.x + c * local.y,
          normalize_angle(origin.theta + local.theta)};
}

/// A pose with the cosine and sine of its heading. Poses given relative to it are placed by rotation and
/// the angle-addition formulas, so a search node's motion primitives cost one sincos per node, not one per
/// sampled pose.
struct OrientedPose {
  Pose pose;
  double cos_theta = 1.0;
  double sin_theta = 0.0;

  OrientedPose() = default;
  /// `cosine` and `sine` must be those of p.theta (to rounding).
  OrientedPose(const Pose& p, double cosine, double sine) : pose(p), cos_theta(cosine), sin_theta(sine) {}
  static OrientedPose of(const Pose& p) {
    double s, c;
    sin_cos(p.theta, s, c);
    return {p, c, s};
  }

  /// `local` (an OrientedPose in this pose's frame) in the world frame; the heading is normalized.
  OrientedPose place(const OrientedPose& local) const {
    const double c = cos_theta, s = sin_theta;
    const Pose& l = local.pose;
    return {{pose.x + c * l.x - s * l.y, pose.y + s * l.x + c * l.y, normalize_angle(pose.theta + l.theta)},
            c * local.cos_theta - s * local.sin_theta,
            s * local.cos_theta + c * local.sin_theta};
  }
};

}  // namespace quadsteer
