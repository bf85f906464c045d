#include "quadsteer/kinematics/robot.hpp"

#include <cmath>
#include <limits>

#include "quadsteer/common/limits.hpp"

namespace quadsteer {

namespace {

constexpr std::array<std::string_view, kModeCount> kModeNames{"ackermann", "lateral", "parallel", "spin"};

/// Counter-steered wheels of a virtual Ackermann vehicle with wheelbase `base` and track `track`
/// (paper eq. 5, with tan φ₁ = base·t/(base − track·t) for t = tan φ, i.e. cot φ₁ = cot φ − track/base).
/// Returns {left angle, left speed factor, right angle, right speed factor} of the front axle;
/// the rear axle mirrors the angles. Speed factors are v_i/v = tanφ/sin φ_i, written without dividing
/// by sin φ_i so that φ = 0 gives exactly 1.
struct AxleSteer {
  double left_angle, left_factor, right_angle, right_factor;
};

AxleSteer counter_steer(double base, double track, double t) {
  const double left_num = base * t, left_den = base - track * t;
  const double right_num = base * t, right_den = base + track * t;
  AxleSteer a{};
  a.left_angle = portable::atan2(left_num, left_den);
  a.left_factor = portable::hypot(left_num, left_den) / base;
  a.right_angle = portable::atan2(right_num, right_den);
  a.right_factor = portable::hypot(right_num, right_den) / base;
  return a;
}

/// Folds an (angle, speed) pair so that the angle lies in (-π/2, π/2]: a wheel turned by π rolling
/// backwards is the same wheel motion.
WheelState folded(double angle, double speed) {
  angle = normalize_angle(angle);
  if (angle > kPi / 2) return {angle - kPi, -speed};
  if (angle <= -kPi / 2) return {angle + kPi, -speed};
  return {angle, speed};
}

}  // namespace

std::string_view mode_name(Mode m) { return kModeNames[static_cast<int>(m)]; }

std::optional<Mode> mode_from_name(std::string_view name) {
  for (Mode m : kAllModes)
    if (mode_name(m) == name) return m;
  return std::nullopt;
}

void require_accepted(const RobotParams& p) {
  using namespace limits;
  const auto radians = [](const Range& degrees) { return Range{deg_to_rad(degrees.lo), deg_to_rad(degrees.hi)}; };
  require("robot.length", p.length, kBodySize);
  require("robot.width", p.width, kBodySize);
  require("robot.wheelbase", p.wheelbase, kAxleSpacing);
  require("robot.track", p.track, kAxleSpacing);
  require("robot.max_steer [rad]", p.max_steer, radians(kMaxSteerDeg));
  require("robot.max_steer_rate [rad/s]", p.max_steer_rate, radians(kMaxSteerRateDeg));
  require("robot.v_ref", p.v_ref, kSpeed);
  require("robot.dt", p.dt, kSamplingTime);
  require("robot.t_switch", p.t_switch, kSwitchTime);
  require("robot.a_max", p.a_max, kAcceleration);
}

Robot::Robot(const RobotParams& params) : params_(params) {}

double Robot::max_curvature(Mode mode) const {
  switch (mode) {
    case Mode::ackermann: return 2.0 * portable::tan(params_.max_steer) / params_.wheelbase;
    case Mode::lateral: return 2.0 * portable::tan(params_.max_steer) / params_.track;
    case Mode::parallel: return params_.max_steer_rate / params_.v_ref;
    case Mode::spin: return std::numeric_limits<double>::infinity();
  }
  return 0.0;
}

double Robot::switch_cost(bool at_start) const {
  const double stop_and_go = params_.v_ref * params_.v_ref / params_.a_max;
  return params_.v_ref * params_.t_switch + (at_start ? 0.5 : 1.0) * stop_and_go;
}

Vec2 Robot::wheel_position(int i) const {
  const double x = (i < 2 ? 0.5 : -0.5) * params_.wheelbase;  // (-1)^⌊(i-1)/2⌋ L/2, 1-based i
  const double y = (i % 2 == 0 ? 0.5 : -0.5) * params_.track;  // (-1)^(i-1) W/2
  return {x, y};
}

double Robot::wheel_circle_radius() const { return 0.5 * portable::hypot(params_.wheelbase, params_.track); }
double Robot::inscribed_radius() const { return 0.5 * std::min(params_.length, params_.width); }
double Robot::circumscribed_radius() const { return 0.5 * portable::hypot(params_.length, params_.width); }

BodyTwist Robot::commanded_twist(Mode mode, double v, double phi) const {
  switch (mode) {
    case Mode::ackermann: return {v, 0.0, v * 2.0 * portable::tan(phi) / params_.wheelbase};
    case Mode::lateral: return {0.0, -v, v * 2.0 * portable::tan(phi) / params_.track};
    case Mode::parallel: return {v * portable::cos(phi), v * portable::sin(phi), 0.0};
    case Mode::spin: return {0.0, 0.0, v / wheel_circle_radius()};
  }
  return {};
}

WheelStates Robot::inverse_kinematics(Mode mode, double v, double phi) const {
  const double L = params_.wheelbase, W = params_.track;
  WheelStates w{};
  switch (mode) {
    case Mode::ackermann: {
      const AxleSteer a = counter_steer(L, W, portable::tan(phi));
      w[0] = folded(a.left_angle, v * a.left_factor);
      w[1] = folded(a.right_angle, v * a.right_factor);
      w[2] = folded(-a.left_angle, v * a.left_factor);
      w[3] = folded(-a.right_angle, v * a.right_factor);
      break;
    }
    case Mode::lateral: {
      // Virtual vehicle driving along the body's right side (frame θ − π/2): its wheelbase is the track W,
      // its track the wheelbase L. Its front axle is the body's right side (FR = its front-left,
      // RR = its front-right), its rear axle the body's left side; angles rotate back by −π/2.
      const AxleSteer a = counter_steer(W, L, portable::tan(phi));
      w[1] = {normalize_angle(a.left_angle - kPi / 2), v * a.left_factor};
      w[3] = {normalize_angle(a.right_angle - kPi / 2), v * a.right_factor};
      w[0] = {normalize_angle(-a.left_angle - kPi / 2), v * a.left_factor};
      w[2] = {normalize_angle(-a.right_angle - kPi / 2), v * a.right_factor};
      break;
    }
    case Mode::parallel:
      for (auto& wheel : w) wheel = {normalize_angle(phi), v};
      break;
    case Mode::spin: {
      // Each wheel rolls tangentially to the wheel circle: direction ⟂ to its position vector.
      for (int i = 0; i < 4; ++i) {
        const Vec2 p = wheel_position(i);
        w[i] = folded(portable::atan2(p.x(), -p.y()), v);
      }
      break;
    }
  }
  return w;
}

BodyTwist Robot::forward_kinematics(const WheelStates& wheels) const {
  // Paper eq. (4) in the body frame: the mean wheel velocity gives the centre's velocity (Σ x_i = Σ y_i = 0),
  // the moment of the wheel velocities about the centre gives the yaw rate.
  BodyTwist t{};
  for (int i = 0; i < 4; ++i) {
    const Vec2 p = wheel_position(i);
    const double c = portable::cos(wheels[i].angle), s = portable::sin(wheels[i].angle), v = wheels[i].speed;
    t.vx += 0.25 * v * c;
    t.vy += 0.25 * v * s;
    t.omega += v * (-p.y() * c + p.x() * s) / (4.0 * p.squaredNorm());
  }
  return t;
}

}  // namespace quadsteer
