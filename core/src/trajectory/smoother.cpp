#include "quadsteer/trajectory/smoother.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "quadsteer/trajectory/clearance.hpp"
#include "quadsteer/trajectory/time_profile.hpp"

namespace quadsteer::trajectory {

namespace {

/// Poses of a smoothed segment are checked at most this far apart, and this much heading or course change apart:
/// the spacing of the planner's own path check (WaypointSpacing).
constexpr double kCheckDistance = 0.05;
constexpr double kCheckTurn = 0.05;
/// Between two such poses near an obstacle (closer than half their displacement), poses every centimetre and
/// 0.01 rad are checked as well.
constexpr double kFineDistance = 0.01;
constexpr double kFineTurn = 0.01;
/// The curvature correction stops when the end is this close [m, rad]; failing that after kMaxCorrections, the
/// smoothed form is given up.
constexpr double kClosure = 1e-10;
constexpr int kMaxCorrections = 20;
/// Curvatures within this fraction of κ_max of the bound count as at the bound.
constexpr double kBoundTolerance = 1e-9;
/// A smoothed form is tried with smoothing_length, then half and a quarter of it, before the raw form is kept.
constexpr std::array<double, 3> kSmoothingScales{1.0, 0.5, 0.25};
/// Rounds of re-solving with the points pushed towards obstacles held harder.
constexpr int kObstacleRounds = 2;
/// After a smoothed form collides, the raw path is pinned around the collision and the points solved again this many
/// times, before a shorter smoothing length is tried.
constexpr int kCollisionRetries = 3;
/// Where every smoothed form of a stretch collides, the raw piece there is kept and the stretches on either side are
/// smoothed on their own, to this depth of splits.
constexpr int kMaxSplits = 4;

Vec2 rot90(const Vec2& v) { return {-v.y(), v.x()}; }
Vec2 unit(double angle) { return {portable::cos(angle), portable::sin(angle)}; }

/// The raw segment sampled every h, and how strongly each point is held to it.
struct RawSamples {
  std::vector<Vec2> points;
  std::vector<double> clearance;  ///< the distance field's bound on the raw footprint's clearance
  std::vector<double> hold;       ///< the deviation weight
  double h = 0.0;
};

RawSamples sample_raw(const DriveSegment& segment, const World& world, const SmoothingOptions& options, int n) {
  RawSamples raw;
  raw.h = segment.curve.length() / n;
  for (int k = 0; k <= n; ++k) {
    const Pose pose = pose_at(segment, world.robot(), raw.h * k);
    raw.points.push_back(pose.position());
    // Beyond free_clearance the bound only needs to say so: the centre's clearance less the circumscribed radius
    // (one look-up) often does, before the disc cover's tighter bound.
    raw.clearance.push_back(clearance_bound_above(world.footprint(), pose, options.free_clearance));
    const double clearance_ratio = options.free_clearance / std::max(raw.clearance.back(), 1e-3);
    raw.hold.push_back(std::max(1.0, clearance_ratio * clearance_ratio));
  }
  return raw;
}

/// Stage 1: the points minimising Σ w_s·|Δ²p|² + Σ hold·|p − raw|², the ends (and in ackermann and lateral the
/// points next to them, on the end tangents) fixed. x and y separate: one factorisation, two columns. The normal
/// equations' matrix is pentadiagonal and keeps its pattern whatever the weights, so Eigen analyses it once per
/// segment and only refactorises it for each smoothing length and obstacle round.
class PointSmoother {
 public:
  PointSmoother(const DriveSegment& segment, const RawSamples& raw) : raw_(raw), fixed_(raw.points) {
    const int n = static_cast<int>(raw.points.size()) - 1;
    const bool tangents = segment.mode != Mode::parallel;
    if (tangents) {
      fixed_[1] = raw.points[0] + raw.h * unit(segment.curve.start_course());
      fixed_[static_cast<std::size_t>(n) - 1] = raw.points.back() - raw.h * unit(segment.curve.end_course());
    }
    first_ = tangents ? 2 : 1;
    last_ = tangents ? n - 2 : n - 1;
    unknowns_ = std::max(0, last_ - first_ + 1);
    if (unknowns_ == 0) return;
    matrix_.resize(unknowns_, unknowns_);
    matrix_.reserve(Eigen::VectorXi::Constant(unknowns_, 3));
    for (int j = 0; j < unknowns_; ++j)  // lower triangle, column by column: the diagonal and two below it
      for (int d = 0; d < 3 && j + d < unknowns_; ++d) matrix_.insert(j + d, j) = 0.0;
    matrix_.makeCompressed();
    solver_.analyzePattern(matrix_);
  }

  /// The smoothed points for smoothing length ℓ and the current hold weights (the raw points if the solve fails).
  std::vector<Vec2> solve(double smoothing_length) {
    std::vector<Vec2> p = fixed_;
    if (unknowns_ == 0) return p;
    const int n = static_cast<int>(p.size()) - 1;
    const double length_ratio = smoothing_length / raw_.h;
    const double w_s = (length_ratio * length_ratio) * (length_ratio * length_ratio);
    std::vector<std::array<double, 3>> band(static_cast<std::size_t>(unknowns_), {0.0, 0.0, 0.0});
    Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(unknowns_, 2);
    for (int k = first_; k <= last_; ++k) {
      band[static_cast<std::size_t>(k - first_)][0] += raw_.hold[static_cast<std::size_t>(k)];
      rhs.row(k - first_) += raw_.hold[static_cast<std::size_t>(k)] * raw_.points[static_cast<std::size_t>(k)].transpose();
    }
    constexpr std::array<double, 3> kSecondDifference{1.0, -2.0, 1.0};
    for (int k = 1; k < n; ++k)
      for (int a = 0; a < 3; ++a) {
        const int ia = k - 1 + a;
        if (ia < first_ || ia > last_) continue;
        for (int b = 0; b < 3; ++b) {
          const int ib = k - 1 + b;
          const double w = w_s * kSecondDifference[static_cast<std::size_t>(a)] * kSecondDifference[static_cast<std::size_t>(b)];
          if (ib < first_ || ib > last_) rhs.row(ia - first_) -= w * p[static_cast<std::size_t>(ib)].transpose();
          else if (ib <= ia) band[static_cast<std::size_t>(ib - first_)][static_cast<std::size_t>(ia - ib)] += w;
        }
      }
    for (int j = 0; j < unknowns_; ++j)
      for (Eigen::SparseMatrix<double>::InnerIterator it(matrix_, j); it; ++it)
        it.valueRef() = band[static_cast<std::size_t>(j)][static_cast<std::size_t>(it.row() - j)];
    solver_.factorize(matrix_);
    if (solver_.info() != Eigen::Success) return raw_.points;
    const Eigen::MatrixX2d x = solver_.solve(rhs);
    for (int k = first_; k <= last_; ++k) p[static_cast<std::size_t>(k)] = x.row(k - first_).transpose();
    return p;
  }

 private:
  const RawSamples& raw_;
  std::vector<Vec2> fixed_;  ///< the raw points with the fixed ones in place
  int first_ = 0, last_ = 0, unknowns_ = 0;
  Eigen::SparseMatrix<double> matrix_;
  // A banded matrix: the natural ordering has no fill-in, so no reordering is needed.
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>> solver_;
};

/// Holds harder (×100, with their neighbours) the points that smoothing moved closer to an obstacle than the raw path
/// was, where that is within free_clearance: the distance field's bound at the smoothed point (heading along its
/// chords) against the raw one. Returns whether any point was found.
bool hold_points_pushed_to_obstacles(const DriveSegment& segment, const World& world, const SmoothingOptions& options,
                                     const std::vector<Vec2>& p, RawSamples& raw) {
  const int n = static_cast<int>(p.size()) - 1;
  std::vector<int> pushed;
  for (int k = 1; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (raw.clearance[i] >= options.free_clearance) continue;
    const Vec2 along = p[i + 1] - p[i - 1];
    const double theta = segment.mode == Mode::parallel ? segment.start_pose.theta
                                                        : portable::atan2(along.y(), along.x()) - segment.heading_offset;
    const FootprintChecker& footprint = world.footprint();
    if (centre_clearance_bound(footprint, {p[i].x(), p[i].y(), theta}) >= raw.clearance[i] - 1e-3)
      continue;  // the quick bound already shows it is no closer
    if (clearance_lower_bound(footprint, {p[i].x(), p[i].y(), theta}) < raw.clearance[i] - 1e-3) pushed.push_back(k);
  }
  for (const int k : pushed)
    for (int j = std::max(0, k - 1); j <= std::min(n, k + 1); ++j) raw.hold[static_cast<std::size_t>(j)] *= 100.0;
  return !pushed.empty();
}

/// Clamps the interior knots to ±κ_max, moving the turning a clamped knot loses (κ excess × its share of arc) to
/// the nearest knots with room for it, so that the profile still turns as much, and in nearly the same place.
void keep_within_limit(std::vector<double>& curvature, const std::vector<double>& share, double kappa_max) {
  const int last = static_cast<int>(curvature.size()) - 2;
  for (int k = 1; k <= last; ++k) {
    double& kappa = curvature[static_cast<std::size_t>(k)];
    if (std::abs(kappa) <= kappa_max) continue;
    const double sign = kappa > 0 ? 1.0 : -1.0;
    double excess = (std::abs(kappa) - kappa_max) * share[static_cast<std::size_t>(k)];
    kappa = sign * kappa_max;
    for (int j = 1; excess > 0 && (k - j >= 1 || k + j <= last); ++j)
      for (const int c : {k - j, k + j}) {
        if (c < 1 || c > last || excess <= 0) continue;
        double& other = curvature[static_cast<std::size_t>(c)];
        const double room = std::max(0.0, (kappa_max - sign * other) * share[static_cast<std::size_t>(c)]);
        const double moved = std::min(room, excess);
        other += sign * moved / share[static_cast<std::size_t>(c)];
        excess -= moved;
      }
  }
}

/// A curvature profile with its knots' arc lengths (chord lengths of the smoothed points).
struct Profile {
  double start_course = 0.0;
  std::vector<double> lengths;    ///< N intervals
  std::vector<double> curvature;  ///< N + 1 knots
};

/// Stage 2a: curvature at each point from the turning angle of its chords, clamped to ±κ_max.
std::optional<Profile> curvature_profile(const DriveSegment& segment, const std::vector<Vec2>& p, double kappa_max) {
  const int n = static_cast<int>(p.size()) - 1;
  Profile out;
  std::vector<Vec2> chord;
  for (int k = 0; k < n; ++k) {
    chord.push_back(p[static_cast<std::size_t>(k) + 1] - p[static_cast<std::size_t>(k)]);
    out.lengths.push_back(chord.back().norm());
    if (!(out.lengths.back() > 1e-9)) return std::nullopt;
  }
  // Knot k carries its points' turning α_k over half of each chord beside it; the end knots repeat their
  // neighbours' curvature (the wheels are set at rest before the segment), so knots 1 and N−1 also carry the
  // first and last half chords. The profile then turns by Σα_k: exactly the polyline's turning.
  out.curvature.assign(static_cast<std::size_t>(n) + 1, 0.0);
  std::vector<double> share(static_cast<std::size_t>(n) + 1, 0.0);
  for (int k = 1; k < n; ++k) {
    const Vec2& a = chord[static_cast<std::size_t>(k) - 1];
    const Vec2& b = chord[static_cast<std::size_t>(k)];
    const double turn = portable::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    double& w = share[static_cast<std::size_t>(k)];
    w = 0.5 * (out.lengths[static_cast<std::size_t>(k) - 1] + out.lengths[static_cast<std::size_t>(k)]);
    if (k == 1) w += 0.5 * out.lengths.front();
    if (k == n - 1) w += 0.5 * out.lengths.back();
    double kappa = turn / w;
    // An arc at the limit (the front-end's curves use κ_max) gives κ_max to rounding: make it exactly that, so that
    // no decision below depends on the last bits.
    if (std::abs(std::abs(kappa) - kappa_max) <= kBoundTolerance * kappa_max) kappa = std::copysign(kappa_max, kappa);
    out.curvature[static_cast<std::size_t>(k)] = kappa;
  }
  keep_within_limit(out.curvature, share, kappa_max);
  out.curvature[0] = out.curvature[1];
  out.curvature[static_cast<std::size_t>(n)] = out.curvature[static_cast<std::size_t>(n) - 1];
  if (segment.mode == Mode::parallel) {
    // The chord leaves at the start course plus half the first interval's turn.
    out.start_course = portable::atan2(chord[0].y(), chord[0].x()) - 0.5 * out.curvature[0] * out.lengths[0];
    out.start_course = segment.curve.start_course() + angle_difference(out.start_course, segment.curve.start_course());
  } else {
    out.start_course = segment.curve.start_course();
  }
  return out;
}

CurvatureCurve curve_of(const DriveSegment& segment, const Profile& profile) {
  std::vector<CurveInterval> intervals;
  intervals.reserve(profile.lengths.size());
  for (std::size_t k = 0; k < profile.lengths.size(); ++k)
    intervals.push_back({profile.lengths[k], profile.curvature[k], profile.curvature[k + 1], 0.0, false});
  return CurvatureCurve(segment.start_pose.position(), profile.start_course, std::move(intervals));
}

/// Stage 2b: Gauss–Newton on the end residual (position, and course but in parallel). Each step is the
/// minimum-norm change of the knot curvatures (in parallel also of the start course) that cancels the linearised
/// residual, with knots that would leave ±κ_max held at the bound (an active set). Returns the closed curve, or
/// nullopt.
std::optional<CurvatureCurve> close_on_end(const DriveSegment& segment, Profile profile, double kappa_max) {
  const bool parallel = segment.mode == Mode::parallel;
  const int rows = parallel ? 2 : 3;
  const int n = static_cast<int>(profile.lengths.size());
  const int columns = n + 1 + (parallel ? 1 : 0);
  const Vec2 target = segment.end_pose.position();
  const double target_course = segment.curve.end_course();
  Eigen::MatrixXd jacobian(rows, columns);
  for (int iteration = 0; iteration <= kMaxCorrections; ++iteration) {
    CurvatureCurve curve = curve_of(segment, profile);
    const Vec2 end = curve.end();
    const Eigen::Vector3d residual(target.x() - end.x(), target.y() - end.y(),
                                   parallel ? 0.0 : target_course - curve.end_course());
    if (!residual.allFinite()) return std::nullopt;
    if (residual.head(2).norm() <= kClosure && std::abs(residual.z()) <= kClosure) return curve;
    if (iteration == kMaxCorrections) break;
    // Column k: ∂end/∂κ_k = ∫ hat_k · rot90(end − p(u)) du ≈ ω_k · rot90(end − p_k), ∂course/∂κ_k = ω_k.
    for (int k = 0; k <= n; ++k) {
      const double omega = 0.5 * ((k > 0 ? profile.lengths[static_cast<std::size_t>(k) - 1] : 0.0) +
                                  (k < n ? profile.lengths[static_cast<std::size_t>(k)] : 0.0));
      const Vec2 d = omega * rot90(end - curve.knot_position(k));
      jacobian(0, k) = d.x();
      jacobian(1, k) = d.y();
      if (!parallel) jacobian(2, k) = omega;
    }
    if (parallel) {
      const Vec2 d = rot90(end - curve.start());
      jacobian(0, n + 1) = d.x();
      jacobian(1, n + 1) = d.y();
    }
    Eigen::VectorXd step = Eigen::VectorXd::Zero(columns);
    Eigen::VectorXd is_free = Eigen::VectorXd::Ones(columns);
    bool settled = false;
    for (int pass = 0; pass < columns && !settled; ++pass) {
      const Eigen::VectorXd wanted = residual.head(rows) - jacobian * step;
      const Eigen::MatrixXd free_jacobian = jacobian * is_free.asDiagonal();
      const Eigen::MatrixXd normal = free_jacobian * jacobian.transpose();
      const Eigen::LDLT<Eigen::MatrixXd> factor(normal);
      if (factor.info() != Eigen::Success || factor.rcond() < 1e-14) return std::nullopt;
      const Eigen::VectorXd trial = step + free_jacobian.transpose() * factor.solve(wanted);
      settled = true;
      for (int k = 0; k <= n; ++k) {
        const double kappa = profile.curvature[static_cast<std::size_t>(k)] + trial(k);
        // A knot at the bound whose step goes out by rounding alone stays free (and is clamped after the step):
        // otherwise which knots are held would depend on the last bit of the arithmetic, and so would the curve.
        if (is_free(k) == 0.0 || std::abs(kappa) <= kappa_max * (1.0 + kBoundTolerance)) continue;
        step(k) = std::clamp(kappa, -kappa_max, kappa_max) - profile.curvature[static_cast<std::size_t>(k)];
        is_free(k) = 0.0;
        settled = false;
      }
      if (settled) step = trial;
    }
    if (!settled || !step.allFinite()) return std::nullopt;
    for (int k = 0; k <= n; ++k) {
      double& kappa = profile.curvature[static_cast<std::size_t>(k)];
      kappa = std::clamp(kappa + step(k), -kappa_max, kappa_max);
    }
    if (parallel) profile.start_course += step(n + 1);
  }
  return std::nullopt;
}

}  // namespace

bool segment_is_free(const DriveSegment& segment, const World& world) { return !first_collision(segment, world); }

std::string_view smoothing_status_name(SmoothingStatus status) {
  switch (status) {
    case SmoothingStatus::smoothed: return "smoothed";
    case SmoothingStatus::partly_smoothed: return "partly_smoothed";
    case SmoothingStatus::not_needed: return "not_needed";
    case SmoothingStatus::disabled: return "disabled";
    case SmoothingStatus::collision: return "collision";
    case SmoothingStatus::not_closed: return "not_closed";
    case SmoothingStatus::slower: return "slower";
  }
  return "";
}

bool has_steer_steps(const DriveSegment& segment, const Robot& robot) {
  if (!segment.translates()) return false;
  const CurvatureCurve& c = segment.curve;
  for (int j = 1; j < c.interval_count(); ++j) {
    const double s = c.knot(j);
    if (largest_wheel_turn(wheels_at(segment, robot, s, j - 1, 0.0), wheels_at(segment, robot, s, j, 0.0)) > 1e-9)
      return true;
  }
  return false;
}

std::optional<double> first_collision(const DriveSegment& segment, const World& world) {
  const FootprintChecker& footprint = world.footprint();
  const Robot& robot = world.robot();
  if (!segment.translates()) return std::nullopt;
  const CurvatureCurve& c = segment.curve;
  const double reach = footprint.circumscribed_radius();
  const double typical_move = kCheckDistance + reach * kCheckTurn;
  Pose a = pose_at(segment, robot, 0.0, 0);
  if (!footprint.is_free(a)) return 0.0;
  double a_bound = clearance_bound_above(footprint, a, 0.5 * typical_move);
  for (int j = 0; j < c.interval_count(); ++j) {
    const CurveInterval& in = c.intervals()[static_cast<std::size_t>(j)];
    const double turn = segment.mode == Mode::parallel ? 0.0 : std::max(std::abs(in.k0), std::abs(in.k1)) * in.length;
    const int m = std::max(1, saturating_int(std::ceil(std::max(in.length / kCheckDistance, turn / kCheckTurn))));
    const double step = in.length / m;
    for (int i = 1; i <= m; ++i) {
      const double s1 = c.knot(j) + step * i;
      const Pose b = pose_at(segment, robot, s1, j);
      if (!footprint.is_free(b)) return s1;
      const double b_bound = clearance_bound_above(footprint, b, 0.5 * typical_move);
      // Every footprint point moves at most `moved` between a and b, so every pose between them is within moved/2
      // of one of them: free if both keep that much clearance. Otherwise check every centimetre in between.
      const double moved = step + reach * turn / m;
      if (!(a_bound > 0.5 * moved && b_bound > 0.5 * moved)) {
        const int fine = std::max(1, saturating_int(std::ceil(std::max(step / kFineDistance, (turn / m) / kFineTurn))));
        for (int k = 1; k < fine; ++k) {
          const double s = s1 - step + step * k / fine;
          if (!footprint.is_free(pose_at(segment, robot, s, j))) return s;
        }
      }
      a = b;
      a_bound = b_bound;
    }
  }
  return std::nullopt;
}

namespace {

/// The whole segment smoothed, or nullopt with `status` and, for a collision, where the last form tried collided.
std::optional<DriveSegment> smooth_whole(const DriveSegment& segment, const World& world, const SmoothingOptions& options,
                                         SmoothingStatus& status, double& hit_at) {
  const bool tangents = segment.mode != Mode::parallel;
  const int n = std::max(tangents ? 5 : 3, saturating_int(std::ceil(segment.curve.length() / options.knot_spacing)));
  const double kappa_max = world.robot().max_curvature(segment.mode);
  RawSamples raw = sample_raw(segment, world, options, n);
  PointSmoother smoother(segment, raw);
  status = SmoothingStatus::not_closed;
  for (const double scale : kSmoothingScales) {
    for (int attempt = 0; attempt <= kCollisionRetries; ++attempt) {
      std::vector<Vec2> points = smoother.solve(scale * options.smoothing_length);
      for (int round = 0; round < kObstacleRounds && hold_points_pushed_to_obstacles(segment, world, options, points, raw);
           ++round)
        points = smoother.solve(scale * options.smoothing_length);
      const std::optional<Profile> profile = curvature_profile(segment, points, kappa_max);
      if (!profile) break;
      std::optional<CurvatureCurve> curve = close_on_end(segment, *profile, kappa_max);
      if (!curve) break;
      DriveSegment smoothed = segment;
      smoothed.curve = std::move(*curve);
      const std::optional<double> hit = first_collision(smoothed, world);
      if (!hit) {
        status = SmoothingStatus::smoothed;
        return smoothed;
      }
      // Pin the raw path around the collision (a footprint length either way) and solve again.
      status = SmoothingStatus::collision;
      hit_at = *hit;
      const double window = world.footprint().length();
      for (std::size_t k = 0; k < raw.hold.size(); ++k)
        if (std::abs(raw.h * static_cast<double>(k) - *hit) <= window) raw.hold[k] *= 100.0;
    }
  }
  return std::nullopt;
}

/// Raw intervals [first, last) of `segment` as a segment of its own, at rest at both ends.
DriveSegment sub_segment(const DriveSegment& segment, const Robot& robot, int first, int last) {
  const CurvatureCurve& c = segment.curve;
  DriveSegment out = segment;
  out.switches_before = first == 0 ? segment.switches_before : 0;
  out.start_pose = first == 0 ? segment.start_pose : pose_at(segment, robot, c.knot(first), first);
  out.end_pose = last == c.interval_count() ? segment.end_pose : pose_at(segment, robot, c.knot(last), last - 1);
  std::vector<CurveInterval> intervals(c.intervals().begin() + first, c.intervals().begin() + last);
  intervals.front().course_jump = 0.0;
  out.curve = CurvatureCurve(out.start_pose.position(), c.course(c.knot(first), first), std::move(intervals));
  return out;
}

/// One segment of `parts` in order: their intervals end to end, each part's course joined to the last one's end (a
/// course jump where they differ: the robot stops there).
DriveSegment joined(const DriveSegment& segment, const std::vector<DriveSegment>& parts) {
  std::vector<CurveInterval> intervals;
  double course = parts.front().curve.start_course();
  for (const DriveSegment& part : parts) {
    const std::size_t from = intervals.size();
    intervals.insert(intervals.end(), part.curve.intervals().begin(), part.curve.intervals().end());
    intervals[from].course_jump = from == 0 ? 0.0 : angle_difference(part.curve.start_course(), course);
    course = part.curve.end_course();
  }
  DriveSegment out = segment;
  out.curve = CurvatureCurve(segment.start_pose.position(), parts.front().curve.start_course(), std::move(intervals));
  return out;
}

/// Smooths raw intervals [first, last); where every form collides, keeps the raw piece around the collision and
/// smooths the stretches on either side on their own (to `depth` splits), stopping at the raw piece's ends.
DriveSegment smooth_parts(const DriveSegment& segment, const World& world, const SmoothingOptions& options, int first,
                          int last, int depth, bool& any_smoothed, SmoothingStatus& status) {
  const DriveSegment part = sub_segment(segment, world.robot(), first, last);
  if (!has_steer_steps(part, world.robot())) return part;
  double hit = 0.0;
  SmoothingStatus whole = SmoothingStatus::not_closed;
  if (std::optional<DriveSegment> smoothed = smooth_whole(part, world, options, whole, hit)) {
    any_smoothed = true;
    return *smoothed;
  }
  if (status != SmoothingStatus::collision) status = whole;
  if (whole != SmoothingStatus::collision || depth == 0 || last - first < 2) return part;
  const int at = first + part.curve.interval_at(hit);
  std::vector<DriveSegment> pieces;
  if (at > first) pieces.push_back(smooth_parts(segment, world, options, first, at, depth - 1, any_smoothed, status));
  pieces.push_back(sub_segment(segment, world.robot(), at, at + 1));
  if (at + 1 < last) pieces.push_back(smooth_parts(segment, world, options, at + 1, last, depth - 1, any_smoothed, status));
  return joined(part, pieces);
}

}  // namespace

std::optional<DriveSegment> smooth_segment(const DriveSegment& segment, const World& world,
                                           const SmoothingOptions& options, SmoothingStatus& status) {
  status = SmoothingStatus::not_closed;
  bool any_smoothed = false;
  DriveSegment out =
      smooth_parts(segment, world, options, 0, segment.curve.interval_count(), kMaxSplits, any_smoothed, status);
  if (!any_smoothed) return std::nullopt;
  // The whole segment, or its free stretches around raw pieces that every smoothed form collided with.
  const auto& in = out.curve.intervals();
  status = std::any_of(in.begin(), in.end(), [](const CurveInterval& i) { return i.raw; }) ? SmoothingStatus::partly_smoothed
                                                                                        : SmoothingStatus::smoothed;
  out.start_pose = segment.start_pose;
  out.end_pose = segment.end_pose;
  return out;
}

}  // namespace quadsteer::trajectory
