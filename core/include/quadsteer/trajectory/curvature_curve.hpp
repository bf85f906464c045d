// Internal header, installed because a public header includes it: not part of the stable API (docs/packaging.md).
// The geometry of one drive segment of the trajectory back-end: the path of the robot's centre as a chain of
// intervals whose curvature changes linearly with arc length (clothoid pieces; constant curvature gives the
// front-end's arcs and lines exactly). A raw segment may jump in curvature, or in course (parallel steps in
// different directions), at an interval boundary; a smoothed one is continuous in both.
#pragma once

#include <vector>

#include "quadsteer/kinematics/geometry.hpp"

namespace quadsteer::trajectory {

/// One interval: length `length`, curvature k0 at its start rising linearly to k1 at its end [1/m], and the
/// course turning by `course_jump` [rad] at its start (0 inside a smooth curve).
struct CurveInterval {
  double length = 0.0;
  double k0 = 0.0;
  double k1 = 0.0;
  double course_jump = 0.0;
  bool raw = false;  ///< one of the planner's own pieces, as it planned it (not made by the smoother)
};

class CurvatureCurve {
 public:
  CurvatureCurve() = default;
  /// Integrates the intervals from `start` with the course `start_course`; every length must be > 0.
  CurvatureCurve(const Vec2& start, double start_course, std::vector<CurveInterval> intervals);

  double length() const { return knot_s_.empty() ? 0.0 : knot_s_.back(); }
  int interval_count() const { return static_cast<int>(intervals_.size()); }
  const std::vector<CurveInterval>& intervals() const { return intervals_; }
  /// Arc length at the start of interval j (j = interval_count() gives the length).
  double knot(int j) const { return knot_s_[static_cast<std::size_t>(j)]; }
  /// Position at the start of interval j (j = interval_count() gives the end).
  const Vec2& knot_position(int j) const { return knot_position_[static_cast<std::size_t>(j)]; }

  /// The interval containing arc length s: the last one whose start is ≤ s (clamped to the curve).
  int interval_at(double s) const;

  /// Position, course and curvature at arc length s, evaluated in `interval` (which must contain s, or s be at
  /// one of its ends): at an interval's start they are those after its jumps.
  Vec2 position(double s, int interval) const;
  double course(double s, int interval) const;
  double curvature(double s, int interval) const;

  Vec2 position(double s) const { return position(s, interval_at(s)); }
  double course(double s) const { return course(s, interval_at(s)); }
  double curvature(double s) const { return curvature(s, interval_at(s)); }

  Vec2 start() const { return knot_position_.front(); }
  Vec2 end() const { return knot_position_.back(); }
  double start_course() const { return start_course_; }
  /// The course at the end of the last interval.
  double end_course() const { return knot_course_.back(); }

 private:
  /// Position and course at distance u into interval j, from the state at its start (after its jump).
  void integrate(int j, double u, Vec2& position, double& course) const;

  double start_course_ = 0.0;
  std::vector<CurveInterval> intervals_;
  std::vector<double> knot_s_;          ///< arc length at each interval start, and the length at the end
  std::vector<Vec2> knot_position_;     ///< position there
  std::vector<double> knot_course_;     ///< course there, before the interval's jump (unwrapped, not normalized)
};

}  // namespace quadsteer::trajectory
