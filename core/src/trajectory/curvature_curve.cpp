#include "quadsteer/trajectory/curvature_curve.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace quadsteer::trajectory {

namespace {

/// Three-point Gauss–Legendre nodes and weights on [0, 1]. It integrates polynomials to degree 5 exactly; over an
/// interval the course turns by at most a few tenths of a radian (|κ|·h), where its error in cos and sin of the
/// quadratic course is below (|κ|·h)⁶·h / 2·10⁶: under 1e-10 m.
constexpr std::array<double, 3> kNodes{0.11270166537925831, 0.5, 0.88729833462074169};
constexpr std::array<double, 3> kWeights{5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};

}  // namespace

CurvatureCurve::CurvatureCurve(const Vec2& start, double start_course, std::vector<CurveInterval> intervals)
    : start_course_(start_course), intervals_(std::move(intervals)) {
  knot_s_.reserve(intervals_.size() + 1);
  knot_position_.reserve(intervals_.size() + 1);
  knot_course_.reserve(intervals_.size() + 1);
  knot_s_.push_back(0.0);
  knot_position_.push_back(start);
  knot_course_.push_back(start_course);
  for (int j = 0; j < interval_count(); ++j) {
    Vec2 p;
    double c;
    integrate(j, intervals_[static_cast<std::size_t>(j)].length, p, c);
    knot_s_.push_back(knot_s_.back() + intervals_[static_cast<std::size_t>(j)].length);
    knot_position_.push_back(p);
    knot_course_.push_back(c);
  }
}

int CurvatureCurve::interval_at(double s) const {
  if (intervals_.empty()) return 0;
  const auto it = std::upper_bound(knot_s_.begin(), knot_s_.end() - 1, s);
  return std::clamp(static_cast<int>(it - knot_s_.begin()) - 1, 0, interval_count() - 1);
}

void CurvatureCurve::integrate(int j, double u, Vec2& position, double& course) const {
  const CurveInterval& in = intervals_[static_cast<std::size_t>(j)];
  const double c0 = knot_course_[static_cast<std::size_t>(j)] + in.course_jump;
  const double slope = (in.k1 - in.k0) / in.length;  // dκ/ds
  position = knot_position_[static_cast<std::size_t>(j)];
  course = c0 + in.k0 * u + 0.5 * slope * u * u;
  if (slope == 0.0) {  // an arc or a line: closed form, as MotionPiece::pose_at
    const double turn = in.k0 * u;
    if (!(std::abs(turn) >= 1e-9)) {
      const double c = c0 + 0.5 * turn;
      position += u * Vec2(portable::cos(c), portable::sin(c));
    } else {
      position += Vec2(portable::sin(c0 + turn) - portable::sin(c0), portable::cos(c0) - portable::cos(c0 + turn)) / in.k0;
    }
    return;
  }
  // cos and sin, not sin_cos: em++ -O3 -msimd128 (Emscripten 3.1.6) miscompiled this loop with the libc sincos,
  // giving cosines off by 2e-4 (found by the native-vs-WASM parity test; a chord came out longer than its arc).
  double sum_cos = 0.0, sum_sin = 0.0;
  for (std::size_t i = 0; i < kNodes.size(); ++i) {
    const double w = kNodes[i] * u;
    const double angle = c0 + in.k0 * w + 0.5 * slope * w * w;
    sum_cos += kWeights[i] * portable::cos(angle);
    sum_sin += kWeights[i] * portable::sin(angle);
  }
  position += u * Vec2(sum_cos, sum_sin);
}

Vec2 CurvatureCurve::position(double s, int interval) const {
  if (intervals_.empty()) return knot_position_.front();
  Vec2 p;
  double c;
  integrate(interval, std::clamp(s - knot(interval), 0.0, intervals_[static_cast<std::size_t>(interval)].length), p,
            c);
  return p;
}

double CurvatureCurve::course(double s, int interval) const {
  if (intervals_.empty()) return start_course_;
  const CurveInterval& in = intervals_[static_cast<std::size_t>(interval)];
  const double u = std::clamp(s - knot(interval), 0.0, in.length);
  return knot_course_[static_cast<std::size_t>(interval)] + in.course_jump + in.k0 * u +
         0.5 * (in.k1 - in.k0) / in.length * u * u;
}

double CurvatureCurve::curvature(double s, int interval) const {
  if (intervals_.empty()) return 0.0;
  const CurveInterval& in = intervals_[static_cast<std::size_t>(interval)];
  const double f = std::clamp((s - knot(interval)) / in.length, 0.0, 1.0);
  return in.k0 + (in.k1 - in.k0) * f;
}

}  // namespace quadsteer::trajectory
