#include "quadsteer/search/primitives.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "quadsteer/common/limits.hpp"
#include "quadsteer/path/path.hpp"

namespace quadsteer {

namespace {

/// How far any point of the footprint can move during a piece: the centre's travel plus the rotation
/// swept at the circumscribed radius.
double sweep_of(const MotionPiece& piece, double circumscribed_radius) {
  return (piece.translates ? piece.length() : 0.0) + std::abs(piece.yaw_rate * piece.length()) * circumscribed_radius;
}

/// The number of poses checked along a piece (the start excluded, the end included): enough that no footprint
/// point moves more than `resolution` between two of them, and a multiple of the piece's waypoint intervals, so
/// that every waypoint make_path puts on it is one of the poses checked. (Fewer let a path through that the
/// planner's own check then refused: a corner clipping a wall between two samples, found by fuzz_plan.)
int checks_for(const MotionPiece& piece, double sweep, double resolution) {
  const int by_sweep = saturating_int(std::ceil(sweep / resolution - 1e-9), 1);
  const int waypoints = waypoint_intervals(piece);
  return saturating_int(static_cast<double>(waypoints) * std::ceil(static_cast<double>(by_sweep) / waypoints), 1);
}

/// A step with its sweep and the poses that check it (piece_is_free's sampling, relative to the origin).
Primitive make_primitive(const MotionPiece& local, double sweep, double resolution) {
  Primitive p;
  p.local = local;
  p.sweep = sweep;
  const int checks = checks_for(local, p.sweep, resolution);
  p.checks.push_back(OrientedPose::of(local.end()));
  for (int k = 1; k < checks; ++k) p.checks.push_back(OrientedPose::of(local.pose_at(local.length() * k / checks)));
  return p;
}

}  // namespace

MotionPiece Primitive::placed_at(const OrientedPose& node) const {
  MotionPiece piece = local;
  piece.start = node.pose;
  piece.course = normalize_angle(node.pose.theta + local.course);
  return piece;
}

namespace {

/// Every mode's steps from the origin.
std::array<std::vector<MotionPiece>, kModeCount> steps_of(const Robot& robot, const PlannerConfig& config) {
  std::array<std::vector<MotionPiece>, kModeCount> pieces;
  auto add = [&](Mode mode, const MotionPiece& local) { pieces[static_cast<int>(mode)].push_back(local); };
  const Pose origin;
  const double step = robot.step_length();
  const double phi_max = robot.params().max_steer;
  const int n = config.steer_samples;
  for (Mode mode : {Mode::ackermann, Mode::lateral})
    for (int direction : {1, -1})
      for (int i = 0; i < n; ++i) {
        const double phi = n == 1 ? 0.0 : -phi_max + 2.0 * phi_max * i / (n - 1);
        add(mode, MotionPiece::steered(robot, mode, origin, direction, phi, step));
      }
  for (int k = 0; k < config.parallel_directions; ++k) {
    const double psi = normalize_angle(kTwoPi * k / config.parallel_directions);
    add(Mode::parallel, MotionPiece::parallel(origin, psi, 0.0, step));
  }
  for (double yaw : {config.spin_step, -config.spin_step}) add(Mode::spin, MotionPiece::spin(robot, origin, yaw));
  return pieces;
}

long long total_checks(const std::array<std::vector<MotionPiece>, kModeCount>& pieces, const Robot& robot,
                       double resolution) {
  long long total = 0;
  for (const auto& mode_pieces : pieces)
    for (const MotionPiece& piece : mode_pieces) total += checks_for(piece, sweep_of(piece, robot.circumscribed_radius()), resolution);
  return total;
}

}  // namespace

long long primitive_check_count(const RobotParams& robot, const PlannerConfig& config, double map_resolution) {
  const Robot r(robot);
  return total_checks(steps_of(r, config), r, map_resolution);
}

std::string primitive_check_problem(long long count) {
  if (count <= limits::kMaxPrimitiveChecks) return "";
  return "the motion primitives would need " + std::to_string(count) + " collision checks (at most " +
         std::to_string(limits::kMaxPrimitiveChecks) +
         "): each step sweeps too far for the map resolution; use a coarser map resolution, a shorter step "
         "(robot.v_ref × robot.dt), a smaller planner.spin_step_deg or fewer planner.steer_samples";
}

MotionPrimitives::MotionPrimitives(const World& world, const PlannerConfig& config)
    : max_direction_change_(world.robot().params().max_steer_rate * world.robot().params().dt) {
  const Robot& robot = world.robot();
  const double resolution = world.map().resolution();
  // The steps first, their samples after counting them: a robot that sweeps far per step over a fine map would
  // need millions of samples, refused here before any is allocated.
  const auto pieces = steps_of(robot, config);
  const std::string problem = primitive_check_problem(total_checks(pieces, robot, resolution));
  if (!problem.empty()) throw std::invalid_argument(problem);
  for (int m = 0; m < kModeCount; ++m)
    for (const MotionPiece& piece : pieces[m])
      by_mode_[m].push_back(make_primitive(piece, sweep_of(piece, robot.circumscribed_radius()), resolution));
}

void MotionPrimitives::expand(Mode mode, const std::optional<Motion>& previous,
                              std::vector<const Primitive*>& out) const {
  out.clear();
  const bool rolling = mode == Mode::parallel && previous && previous->mode == Mode::parallel;
  for (const Primitive& p : by_mode_[static_cast<int>(mode)]) {
    if (rolling && std::abs(angle_difference(p.local.motion.steer, previous->steer)) > max_direction_change_ + 1e-9)
      continue;
    out.push_back(&p);
  }
}

namespace {

/// Below this much travel between two poses, an interval the clearance tests cannot certify is refused: the
/// footprint passes within half of it of a wall, and halving further would cost more than it could save.
constexpr double kFinestTravel = 1e-3;  // [m]

/// A pose along a motion, with what is known of its clearance so far.
struct Sample {
  double s = 0.0;           ///< arc length along the motion
  OrientedPose pose;
  double clearance = 0.0;   ///< a lower bound on the footprint's distance to every obstacle (0: none known)
  double clear_by = 0.0;    ///< the footprint grown by this much is known to be free (0: not tested)
};

/// The free space between two free poses of one motion, certified rather than sampled (docs/collision.md,
/// "Between samples"). `pose_at(s)` gives the motion's pose at arc length s.
template <class PoseAt>
class IntervalCertifier {
 public:
  IntervalCertifier(const FootprintChecker& footprint, const MotionPiece& piece, PoseAt pose_at)
      : footprint_(footprint),
        pose_at_(pose_at),
        straight_(piece.translates && piece.yaw_rate == 0.0 && piece.course_rate == 0.0) {}

  /// A sample at arc length s: whether its footprint is free, with its clearance bound filled in.
  bool sample(double s, const OrientedPose& pose, Sample& out) const {
    out = {s, pose, footprint_.clearance_lower_bound(pose), 0.0};
    return out.clearance > 0.0 || footprint_.is_free(pose);
  }

  /// Whether the footprint stays free from a to b, both free, no footprint point travelling farther than `travel`
  /// in between. Every point in between is within δ₁ of where it is at a and δ₂ of where it is at b, δ₁ + δ₂ ≤
  /// travel: clearances at a and b that add up to more than the travel certify the interval.
  bool is_free(Sample& a, Sample& b, double travel) const {
    if (a.clearance + b.clearance > travel) return true;
    if (straight_) {
      // A straight translation sweeps the convex hull of its two footprints, which lies inside the footprint
      // stretched by the displacement's components along and across the heading — and is that rectangle when
      // the robot moves along one of its axes, so there a refusal is exact.
      const double dx = b.pose.pose.x - a.pose.pose.x, dy = b.pose.pose.y - a.pose.pose.y;
      const double along = std::abs(dx * a.pose.cos_theta + dy * a.pose.sin_theta);
      const double across = std::abs(-dx * a.pose.sin_theta + dy * a.pose.cos_theta);
      const OrientedPose middle{{0.5 * (a.pose.pose.x + b.pose.pose.x), 0.5 * (a.pose.pose.y + b.pose.pose.y), a.pose.pose.theta},
                                a.pose.cos_theta, a.pose.sin_theta};
      if (footprint_.rectangle_is_free(middle, 0.5 * (footprint_.length() + along), 0.5 * (footprint_.width() + across)))
        return true;
      if (along <= 1e-12 * travel || across <= 1e-12 * travel) return false;
    } else if (clear_by(a, 0.5 * travel) && clear_by(b, 0.5 * travel)) {
      return true;
    }
    if (travel <= kFinestTravel) return false;
    Sample m;
    const double s_m = 0.5 * (a.s + b.s);
    if (!sample(s_m, pose_at_(s_m), m)) return false;
    return is_free(a, m, 0.5 * travel) && is_free(m, b, 0.5 * travel);
  }

 private:
  /// Whether the footprint grown by r is free, remembered per sample (a sample is the end of one interval and
  /// the start of the next).
  bool clear_by(Sample& x, double r) const {
    if (x.clear_by >= r) return true;
    if (!footprint_.is_clear_by(x.pose, r)) return false;
    x.clear_by = r;
    return true;
  }

  const FootprintChecker& footprint_;
  PoseAt pose_at_;
  bool straight_;
};

template <class PoseAt>
IntervalCertifier<PoseAt> certifier(const FootprintChecker& footprint, const MotionPiece& piece, PoseAt pose_at) {
  return IntervalCertifier<PoseAt>(footprint, piece, pose_at);
}

/// Whether a motion of `n` equal intervals stays free: `sample_pose(k)` is its pose after k of them (k = 1 … n),
/// `start` its first pose, assumed free. The end is tested first: a motion into an obstacle usually collides there.
template <class PoseAt, class SamplePose>
bool motion_is_free(const IntervalCertifier<PoseAt>& between, const OrientedPose& start, const OrientedPose& end,
                    double length, int n, double travel, SamplePose sample_pose) {
  Sample last, previous, next;
  if (!between.sample(length, end, last)) return false;
  between.sample(0.0, start, previous);
  for (int k = 1; k <= n; ++k) {
    Sample& here = k < n ? next : last;
    if (k < n && !between.sample(length * k / n, sample_pose(k), next)) return false;
    if (!between.is_free(previous, here, travel)) return false;
    previous = here;
  }
  return true;
}

}  // namespace

bool step_is_free(const FootprintChecker& footprint, const Primitive& step, const OrientedPose& node) {
  // No point of the footprint moves farther than `sweep` during the step.
  if (footprint.certainly_free_within(node, step.sweep)) return true;
  const int n = static_cast<int>(step.checks.size());
  const auto between = certifier(footprint, step.local, [&](double s) {
    return node.place(OrientedPose::of(step.local.pose_at(s)));
  });
  return motion_is_free(between, node, node.place(step.checks.front()), step.local.length(), n, step.sweep / n,
                        [&](int k) { return node.place(step.checks[static_cast<std::size_t>(k)]); });
}

namespace {

/// The poses of a piece at s = k·step, k = 1, 2, …, with their headings' cosines and sines, by rotation: one
/// sincos per piece instead of two per pose. The centre advances along the chord of each step,
/// 2·sin(δ/2)/κ long (the step itself on a straight line) at the course's mean direction over the step.
class PieceSampler {
 public:
  PieceSampler(const MotionPiece& piece, double step)
      : position_(piece.start.x, piece.start.y), theta0_(piece.start.theta), yaw_step_(piece.yaw_rate * step),
        translates_(piece.translates) {
    const double turn = piece.course_rate * step;
    chord_ = std::abs(turn) < 1e-9 ? step : 2.0 * portable::sin(0.5 * turn) / piece.course_rate;
    double s, c;
    sin_cos(piece.course + 0.5 * turn, s, c);
    chord_direction_ = {c, s};
    sin_cos(turn, s, c);
    course_rotation_ = {c, s};
    sin_cos(piece.start.theta, s, c);
    heading_ = {c, s};
    sin_cos(yaw_step_, s, c);
    heading_rotation_ = {c, s};
  }

  OrientedPose next() {
    ++k_;
    if (translates_) {
      position_ += chord_ * chord_direction_;
      chord_direction_ = rotated(chord_direction_, course_rotation_);
    }
    heading_ = rotated(heading_, heading_rotation_);
    return {{position_.x(), position_.y(), normalize_angle(theta0_ + k_ * yaw_step_)}, heading_.x(), heading_.y()};
  }

 private:
  static Vec2 rotated(const Vec2& v, const Vec2& by) {
    return {v.x() * by.x() - v.y() * by.y(), v.x() * by.y() + v.y() * by.x()};
  }

  Vec2 position_;
  double theta0_, yaw_step_;
  bool translates_;
  double chord_ = 0.0;
  Vec2 chord_direction_, course_rotation_, heading_, heading_rotation_;
  int k_ = 0;
};

}  // namespace

bool piece_is_free(const World& world, const MotionPiece& piece) {
  const double sweep = sweep_of(piece, world.robot().circumscribed_radius());
  const FootprintChecker& footprint = world.footprint();
  if (footprint.certainly_free_within(OrientedPose::of(piece.start), sweep)) return true;
  const int checks = checks_for(piece, sweep, world.map().resolution());
  const auto between = certifier(footprint, piece, [&](double s) { return OrientedPose::of(piece.pose_at(s)); });
  PieceSampler samples(piece, piece.length() / checks);
  return motion_is_free(between, OrientedPose::of(piece.start), OrientedPose::of(piece.end()), piece.length(), checks,
                        sweep / checks, [&](int) { return samples.next(); });
}

}  // namespace quadsteer
