#include "quadsteer/search/primitives.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "quadsteer/common/limits.hpp"
#include "quadsteer/path/path.hpp"

namespace quadsteer {

namespace {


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

double footprint_travel(const MotionPiece& piece, double circumscribed_radius) {
  return (piece.translates ? piece.length() : 0.0) + std::abs(piece.yaw_rate * piece.length()) * circumscribed_radius;
}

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
    for (const MotionPiece& piece : mode_pieces) total += checks_for(piece, footprint_travel(piece, robot.circumscribed_radius()), resolution);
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
  const DriveTimer timer(robot, drive_limits(robot, config.drive_speed));
  for (int m = 0; m < kModeCount; ++m)
    for (const MotionPiece& piece : pieces[m]) {
      by_mode_[m].push_back(make_primitive(piece, footprint_travel(piece, robot.circumscribed_radius()), resolution));
      by_mode_[m].back().drive_input = timer.input_of(piece);
    }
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

/// A pose along a motion, with what is known of its clearance.
struct Sample {
  double at = 0.0;         ///< where along the motion, in sample intervals (0 … n)
  OrientedPose pose;
  double clearance = 0.0;  ///< a lower bound on the footprint's distance to every obstacle (0: none known)
};

/// The free space along one motion, certified rather than sampled (docs/collision.md, "Between samples"): an
/// interval is certified by its two ends' clearances or by the hull of their footprints, or else halved at its
/// middle pose, from the whole motion down. The motion is divided into n sample intervals (the table of poses a
/// search step carries); `pose_at(u)` gives its pose u intervals from the start, u ∈ [0, n], from the table where
/// u is whole.
template <class PoseAt>
class MotionCertifier {
 public:
  MotionCertifier(const FootprintChecker& footprint, const MotionPiece& piece, int n, double sweep, PoseAt pose_at)
      : footprint_(footprint),
        pose_at_(pose_at),
        travel_per_interval_(sweep / n),
        turn_per_interval_(std::max(std::abs(piece.yaw_rate), piece.translates ? std::abs(piece.course_rate) : 0.0) *
                           piece.length() / n) {}

  /// A sample u intervals along: whether its footprint is free, with its clearance bound filled in.
  bool sample(double u, const OrientedPose& pose, Sample& out) const {
    out = {u, pose, footprint_.clearance_lower_bound(pose)};
    return out.clearance > 0.0 || footprint_.is_free(pose);
  }

  /// Whether the footprint stays free from a to b, both free.
  bool is_free(const Sample& a, const Sample& b) const {
    // No footprint point travels farther than δ in between; each is within δ₁ of where it is at a and δ₂ of where
    // it is at b, δ₁ + δ₂ ≤ δ: clearances at a and b that add up to more than δ certify the interval.
    const double travel = travel_per_interval_ * (b.at - a.at);
    if (a.clearance + b.clearance > travel) return true;
    // Each point moves along a circular arc (about the motion's instantaneous centre, or a translated one in
    // parallel) turning by Δ, at most δ long, so it stays within δ·Δ/8 (the arc's sagitta) of the chord between its
    // two ends, and the chord lies in the hull of the two footprints. A straight move sweeps exactly that hull.
    const double turn = turn_per_interval_ * (b.at - a.at);
    if (footprint_.hull_is_free(a.pose, b.pose, travel * turn / 8.0)) return true;
    if (turn == 0.0 || travel <= kFinestTravel) return false;
    // Halve at a table pose while the interval spans two or more, in between below that.
    const double u = b.at - a.at >= 2.0 ? std::floor(0.5 * (a.at + b.at)) : 0.5 * (a.at + b.at);
    Sample m;
    if (!sample(u, pose_at_(u), m)) return false;
    return is_free(a, m) && is_free(m, b);
  }

 private:
  const FootprintChecker& footprint_;
  PoseAt pose_at_;
  double travel_per_interval_;
  double turn_per_interval_;
};

/// Whether a motion of n sample intervals from `start` (free, with clearance bound `start_clearance`) to `end` stays
/// free. The end is tested first: a motion into an obstacle usually collides there.
template <class PoseAt>
bool motion_is_free(const FootprintChecker& footprint, const MotionPiece& piece, int n, double sweep,
                    const OrientedPose& start, double start_clearance, const OrientedPose& end, PoseAt pose_at) {
  const MotionCertifier<PoseAt> certifier(footprint, piece, n, sweep, pose_at);
  const Sample first{0.0, start, start_clearance};
  Sample last;
  if (!certifier.sample(n, end, last)) return false;
  return certifier.is_free(first, last);
}

}  // namespace

bool step_is_free(const FootprintChecker& footprint, const Primitive& step, const OrientedPose& node,
                  double node_clearance) {
  // No point of the footprint moves farther than `sweep` during the step.
  if (node_clearance > step.sweep) return true;
  const int n = static_cast<int>(step.checks.size());
  const double length = step.local.length();
  return motion_is_free(footprint, step.local, n, step.sweep, node, node_clearance, node.place(step.checks.front()),
                        [&](double u) {
                          const double k = std::floor(u);
                          if (k == u && k >= 1.0 && k < n) return node.place(step.checks[static_cast<std::size_t>(k)]);
                          return node.place(OrientedPose::of(step.local.pose_at(length * u / n)));
                        });
}

bool step_is_free(const FootprintChecker& footprint, const Primitive& step, const OrientedPose& node) {
  return step_is_free(footprint, step, node, footprint.clearance_lower_bound(node));
}

bool piece_is_free(const World& world, const MotionPiece& piece) {
  const double sweep = footprint_travel(piece, world.robot().circumscribed_radius());
  const FootprintChecker& footprint = world.footprint();
  const OrientedPose start = OrientedPose::of(piece.start);
  const double clearance = footprint.clearance_lower_bound(start);
  if (clearance > sweep) return true;
  const int n = checks_for(piece, sweep, world.map().resolution());
  const double length = piece.length();
  return motion_is_free(footprint, piece, n, sweep, start, clearance, OrientedPose::of(piece.end()),
                        [&](double u) { return OrientedPose::of(piece.pose_at(length * u / n)); });
}

}  // namespace quadsteer
