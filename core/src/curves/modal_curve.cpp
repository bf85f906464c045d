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
    const Vec2 centre = p0 + sign * radius * Vec2(-std::sin(c0), std::cos(c0));
    const Vec2 to_target = p1 - centre;
    const double d2 = to_target.squaredNorm(), r2 = radius * radius;
    if (d2 < r2) continue;  // the target lies inside this turning circle
    const double tangent = std::sqrt(d2 - r2);
    const double bearing = std::atan2(to_target.y(), to_target.x());
    const double course = bearing + sign * std::atan2(radius, tangent);
    const double arc = positive_angle(sign * (course - c0));
    const double length = radius * arc + tangent;
    if (length < best.length) best = {sign, arc, tangent, normalize_angle(course), length};
  }
  return best;
}

}  // namespace

Pose ModalCurve::end() const { return pieces.empty() ? Pose{} : pieces.back().end(); }

ModalConnector::ModalConnector(const Robot& robot, const CostWeights& weights, double parallel_heading_tolerance)
    : robot_(robot),
      cost_(weights, robot),
      parallel_tolerance_(parallel_heading_tolerance),
      ackermann_rs_(1.0 / robot.max_curvature(Mode::ackermann)),
      lateral_rs_(1.0 / robot.max_curvature(Mode::lateral)) {}

ModalCurve ModalConnector::connect(Mode mode, const Pose& from, const Pose& to,
                                   const std::optional<Motion>& previous) const {
  ModalCurve curve;
  switch (mode) {
    case Mode::ackermann:
    case Mode::lateral: curve = reeds_shepp_curve(mode, from, to); break;
    case Mode::parallel: curve = parallel_curve(from, to, previous); break;
    case Mode::spin: curve = spin_curve(from, to); break;
  }
  curve.mode = mode;
  if (curve.exists) finish(curve, previous);
  return curve;
}

double ModalConnector::length(Mode mode, const Pose& from, const Pose& to) const {
  switch (mode) {
    case Mode::ackermann: return ackermann_rs_.distance(from, to);
    case Mode::lateral: return lateral_rs_.distance(to_lateral_frame(from), to_lateral_frame(to));
    case Mode::parallel:
      if (std::abs(angle_difference(to.theta, from.theta)) > parallel_tolerance_) return kInf;
      return std::hypot(to.x - from.x, to.y - from.y);
    case Mode::spin:
      if (std::hypot(to.x - from.x, to.y - from.y) > kSpinPositionTolerance) return kInf;
      return std::abs(angle_difference(to.theta, from.theta)) * robot_.wheel_circle_radius();
  }
  return kInf;
}

ModalCurve ModalConnector::reeds_shepp_curve(Mode mode, const Pose& from, const Pose& to) const {
  const bool lateral = mode == Mode::lateral;
  const rs::ReedsShepp& solver = lateral ? lateral_rs_ : ackermann_rs_;
  const rs::Path path = lateral ? solver.shortest(to_lateral_frame(from), to_lateral_frame(to))
                                : solver.shortest(from, to);
  ModalCurve curve;
  curve.exists = true;
  curve.word = path.word();
  const double kappa = 1.0 / solver.radius();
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

ModalCurve ModalConnector::parallel_curve(const Pose& from, const Pose& to,
                                          const std::optional<Motion>& previous) const {
  ModalCurve curve;
  if (std::abs(angle_difference(to.theta, from.theta)) > parallel_tolerance_) return curve;
  curve.exists = true;
  const Vec2 p0 = from.position(), p1 = to.position();
  const double distance = (p1 - p0).norm();
  if (distance == 0.0) return curve;
  const bool rolling = previous && previous->mode == Mode::parallel;
  if (!rolling) {  // from rest the wheels can point anywhere: a straight translation
    const double course = std::atan2(p1.y() - p0.y(), p1.x() - p0.x());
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
  if (std::hypot(to.x - from.x, to.y - from.y) > kSpinPositionTolerance) return curve;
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
