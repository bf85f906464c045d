#include "quadsteer/curves/modal_curve.hpp"

#include <cmath>
#include <limits>

namespace quadsteer {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double curvature_of(rs::Steer steer, double kappa) {
  switch (steer) {
    case rs::Steer::left: return kappa;
    case rs::Steer::right: return -kappa;
    case rs::Steer::straight: return 0.0;
  }
  return 0.0;
}

/// Wraps into [0, 2π).
double positive_angle(double a) {
  a = std::fmod(a, kTwoPi);
  return a < 0 ? a + kTwoPi : a;
}

/// Shortest turn-then-straight path to a point for a course c0 that turns at most κ per metre
/// (Dubins' point-target result: an arc then a tangent line). Returns {turn sign, arc angle, tangent, course}.
struct TurnThenStraight {
  double sign = 0, arc = 0, tangent = 0, course = 0, length = kInf;
};

TurnThenStraight turn_then_straight(const Vec2& p0, double c0, const Vec2& p1, double radius) {
  TurnThenStraight best;
  for (double sign : {1.0, -1.0}) {
    const Vec2 centre = p0 + sign * radius * Vec2(-portable::sin(c0), portable::cos(c0));
    const Vec2 to_target = p1 - centre;
    const double d2 = to_target.squaredNorm(), r2 = radius * radius;
    if (d2 < r2) continue;  // the target lies inside this turning circle
    const double tangent = std::sqrt(d2 - r2);
    const double bearing = portable::atan2(to_target.y(), to_target.x());
    const double course = bearing + sign * portable::atan2(radius, tangent);
    const double arc = positive_angle(sign * (course - c0));
    const double length = radius * arc + tangent;
    if (length < best.length) best = {sign, arc, tangent, normalize_angle(course), length};
  }
  return best;
}

}  // namespace

Pose ModalCurve::end() const { return pieces.empty() ? start : pieces.back().end(); }

namespace {

/// The cost model (kinematics/cost.hpp) on a mode's minimum-radius arcs and straight lines, from rest.
rs::Pricing pricing_of(Mode mode, const Robot& robot, const CostWeights& w) {
  const double steps_per_metre = 1.0 / robot.step_length();
  const double phi = robot.params().max_steer;
  const double reverse = mode == Mode::ackermann ? w.reverse * steps_per_metre : 0.0;
  const double steer = w.steer * phi * steps_per_metre;
  rs::Pricing p;
  p.straight_forward = 1.0;
  p.straight_reverse = 1.0 + reverse;
  p.arc_forward = 1.0 + steer;
  p.arc_reverse = 1.0 + reverse + steer;
  p.steer_change = w.steer_change * phi;
  p.direction_change = w.direction_change;
  return p;
}

/// The time estimate of a mode's Reeds–Shepp words (ModalConnector's time pricing): every metre at v_max, and at a
/// junction a stop — braking and accelerating again take v_max/a_max more than cruising through — with the wheels
/// turning from straight to full lock (per unit of steer change) at φ̇max.
rs::Pricing time_pricing_of(Mode mode, const Robot& robot, const MotionLimits& limits) {
  const double per_metre = 1.0 / limits.v_max, stop = limits.v_max / limits.a_max;
  const double lock_turn = largest_wheel_turn(robot.inverse_kinematics(mode, 0.0, 0.0),
                                              robot.inverse_kinematics(mode, 0.0, robot.params().max_steer));
  rs::Pricing p;
  p.straight_forward = p.straight_reverse = p.arc_forward = p.arc_reverse = per_metre;
  p.steer_change = stop + lock_turn / limits.steer_rate;
  p.direction_change = stop;
  return p;
}

}  // namespace

ModalConnector::ModalConnector(const Robot& robot, const CostWeights& weights,
                               const std::optional<MotionLimits>& time_limits)
    : robot_(robot),
      cost_(weights, robot),
      ackermann_rs_(1.0 / robot.max_curvature(Mode::ackermann)),
      lateral_rs_(1.0 / robot.max_curvature(Mode::lateral)),
      ackermann_pricing_(time_limits ? time_pricing_of(Mode::ackermann, robot, *time_limits)
                                     : pricing_of(Mode::ackermann, robot, weights)),
      lateral_pricing_(time_limits ? time_pricing_of(Mode::lateral, robot, *time_limits)
                                   : pricing_of(Mode::lateral, robot, weights)),
      parallel_price_per_metre_(time_limits ? 1.0 / time_limits->v_max : 1.0) {}

rs::Pricing ModalConnector::pricing(Mode mode, const std::optional<Motion>& previous) const {
  rs::Pricing p = rest_pricing(mode);
  if (previous && previous->mode == mode) {
    p.has_previous = true;
    p.previous_steer = previous->steer / robot_.params().max_steer;
    p.previous_direction = previous->direction;
  }
  return p;
}

namespace {

/// The pose in the frame a Reeds–Shepp solver of `mode` works in.
Pose solver_frame(Mode mode, const Pose& p) { return mode == Mode::lateral ? to_lateral_frame(p) : p; }

}  // namespace

namespace {

/// Curves join finite poses only: a non-finite coordinate has no curve (and would turn lengths into NaN).
bool finite_poses(const Pose& a, const Pose& b) {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.theta) && std::isfinite(b.x) &&
         std::isfinite(b.y) && std::isfinite(b.theta);
}

}  // namespace

ModalCurve ModalConnector::connect(Mode mode, const Pose& from, const Pose& to, const std::optional<Motion>& previous,
                                   CurveChoice choice, double heading_tolerance) const {
  ModalCurve curve;
  curve.mode = mode;
  if (!finite_poses(from, to)) return curve;
  switch (mode) {
    case Mode::ackermann:
    case Mode::lateral: {
      const Pose a = solver_frame(mode, from), b = solver_frame(mode, to);
      if (choice == CurveChoice::shortest) {
        curve = reeds_shepp_curve(mode, from, solver(mode).shortest(a, b));
      } else {
        rs::PricedPath cheapest;
        solver(mode).cheapest(a, b, pricing(mode, previous), &cheapest, 1);
        curve = reeds_shepp_curve(mode, from, cheapest.path);
      }
      break;
    }
    case Mode::parallel: curve = parallel_curve(from, to, previous, heading_tolerance); break;
    case Mode::spin: curve = spin_curve(from, to); break;
  }
  curve.mode = mode;
  curve.start = from;
  if (curve.exists) finish(curve, previous);
  return curve;
}

void ModalConnector::cheapest(Mode mode, const Pose& from, const Pose& to, const std::optional<Motion>& previous,
                              double heading_tolerance, int count, std::vector<ModalCurve>& out) const {
  if (!finite_poses(from, to)) return;
  if (mode == Mode::parallel || mode == Mode::spin) {
    ModalCurve curve = connect(mode, from, to, previous, CurveChoice::cheapest, heading_tolerance);
    if (curve.exists) out.push_back(std::move(curve));
    return;
  }
  std::array<rs::PricedPath, rs::kMaxCheapest> paths;
  const int n = solver(mode).cheapest(solver_frame(mode, from), solver_frame(mode, to), pricing(mode, previous),
                                      paths.data(), count);
  for (int i = 0; i < n; ++i) {
    ModalCurve curve = reeds_shepp_curve(mode, from, paths[i].path);
    if (!curve.exists) continue;
    curve.mode = mode;
    curve.start = from;
    finish(curve, previous);
    out.push_back(std::move(curve));
  }
}

double ModalConnector::cheapest_cost(Mode mode, const Pose& from, const Pose& to, double heading_tolerance) const {
  if (!finite_poses(from, to)) return std::numeric_limits<double>::infinity();
  switch (mode) {
    case Mode::ackermann:
    case Mode::lateral:
      return solver(mode).cheapest_cost(solver_frame(mode, from), solver_frame(mode, to), rest_pricing(mode));
    case Mode::parallel:
    case Mode::spin: return parallel_price_per_metre_ * length(mode, from, to, heading_tolerance);  // from rest: length
  }
  return kInf;
}

double ModalConnector::length(Mode mode, const Pose& from, const Pose& to, double heading_tolerance) const {
  if (!finite_poses(from, to)) return std::numeric_limits<double>::infinity();
  switch (mode) {
    case Mode::ackermann:
    case Mode::lateral: return solver(mode).distance(solver_frame(mode, from), solver_frame(mode, to));
    case Mode::parallel:
      if (std::abs(angle_difference(to.theta, from.theta)) > heading_tolerance + kParallelHeadingSlack) return kInf;
      return portable::hypot(to.x - from.x, to.y - from.y);
    case Mode::spin:
      if (portable::hypot(to.x - from.x, to.y - from.y) > kSpinPositionTolerance) return kInf;
      return std::abs(angle_difference(to.theta, from.theta)) * robot_.wheel_circle_radius();
  }
  return kInf;
}

ModalCurve ModalConnector::reeds_shepp_curve(Mode mode, const Pose& from, const rs::Path& path) const {
  ModalCurve curve;
  // Poses 1e154 m apart overflow the solver's squares: no curve rather than infinite pieces.
  if (!std::isfinite(path.length)) return curve;
  curve.exists = true;
  curve.word = path.word();
  const double kappa = 1.0 / solver(mode).radius();
  Pose at = from;
  for (int i = 0; i < path.count; ++i) {
    const rs::Segment& seg = path.segments[i];
    if (seg.length == 0.0) continue;
    const int direction = seg.length > 0 ? 1 : -1;
    curve.pieces.push_back(MotionPiece::with_curvature(robot_, mode, at, direction,
                                                       curvature_of(seg.steer, kappa), std::abs(seg.length)));
    at = curve.pieces.back().end();
  }
  return curve;
}

ModalCurve ModalConnector::parallel_curve(const Pose& from, const Pose& to, const std::optional<Motion>& previous,
                                          double heading_tolerance) const {
  ModalCurve curve;
  if (std::abs(angle_difference(to.theta, from.theta)) > heading_tolerance + kParallelHeadingSlack) return curve;
  curve.exists = true;
  const Vec2 p0 = from.position(), p1 = to.position();
  const double distance = (p1 - p0).norm();
  if (distance == 0.0) return curve;
  const bool rolling = previous && previous->mode == Mode::parallel;
  if (!rolling) {  // from rest the wheels can point anywhere: a straight translation
    const double course = portable::atan2(p1.y() - p0.y(), p1.x() - p0.x());
    curve.word = "S";
    curve.pieces.push_back(MotionPiece::parallel(from, normalize_angle(course - from.theta), 0.0, distance));
    return curve;
  }
  const double radius = 1.0 / robot_.max_curvature(Mode::parallel);
  const double c0 = normalize_angle(from.theta + previous->steer);
  const TurnThenStraight t = turn_then_straight(p0, c0, p1, radius);
  curve.word = t.arc > 0 ? "CS" : "S";
  if (t.arc > 0) curve.pieces.push_back(MotionPiece::parallel(from, previous->steer, t.sign / radius, radius * t.arc));
  const Pose turned = curve.pieces.empty() ? from : curve.pieces.back().end();
  if (t.tangent > 0)
    curve.pieces.push_back(MotionPiece::parallel(turned, normalize_angle(t.course - from.theta), 0.0, t.tangent));
  return curve;
}

ModalCurve ModalConnector::spin_curve(const Pose& from, const Pose& to) const {
  ModalCurve curve;
  if (portable::hypot(to.x - from.x, to.y - from.y) > kSpinPositionTolerance) return curve;
  curve.exists = true;
  curve.word = "spin";
  const double yaw = angle_difference(to.theta, from.theta);
  if (yaw != 0.0) curve.pieces.push_back(MotionPiece::spin(robot_, from, yaw));
  return curve;
}

void ModalConnector::finish(ModalCurve& curve, const std::optional<Motion>& previous) const {
  std::optional<Motion> before = previous && previous->mode == curve.mode ? previous : std::nullopt;
  curve.length = 0.0;
  curve.cost = 0.0;
  for (const MotionPiece& piece : curve.pieces) {
    curve.length += piece.length();
    curve.cost += cost_.piece_cost(piece, before);
    before = piece.motion;
  }
}

}  // namespace quadsteer
