// Planar geometry shared by every part of quadsteer: poses, angles, 2-D vectors.
// Conventions: metres and radians, world frame x right / y up, heading θ counter-clockwise from +x.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace quadsteer {

using Vec2 = Eigen::Vector2d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

/// Wraps an angle into (-π, π].
inline double normalize_angle(double a) {
  a = std::fmod(a, kTwoPi);
  if (a <= -kPi) a += kTwoPi;
  if (a > kPi) a -= kTwoPi;
  return a;
}

/// The signed smallest rotation taking angle `from` to angle `to`, in (-π, π].
inline double angle_difference(double to, double from) { return normalize_angle(to - from); }

/// A robot configuration: position of the body centre and heading of the body's longitudinal axis.
struct Pose {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Vec2 position() const { return {x, y}; }
};

/// Expresses `p` (world frame) in the frame of `origin`.
inline Pose to_local(const Pose& origin, const Pose& p) {
  const double dx = p.x - origin.x, dy = p.y - origin.y;
  const double c = std::cos(origin.theta), s = std::sin(origin.theta);
  return {c * dx + s * dy, -s * dx + c * dy, normalize_angle(p.theta - origin.theta)};
}

/// Expresses `local` (frame of `origin`) in the world frame.
inline Pose to_world(const Pose& origin, const Pose& local) {
  const double c = std::cos(origin.theta), s = std::sin(origin.theta);
  return {origin.x + c * local.x - s * local.y, origin.y + s * local.x + c * local.y,
          normalize_angle(origin.theta + local.theta)};
}

}  // namespace quadsteer
