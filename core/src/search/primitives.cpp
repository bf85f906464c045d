#include "quadsteer/search/primitives.hpp"

#include <algorithm>
#include <cmath>

namespace quadsteer {

MotionPrimitives::MotionPrimitives(const Robot& robot, const PlannerConfig& config)
    : robot_(robot),
      step_(robot.step_length()),
      max_direction_change_(robot.params().max_steer_rate * robot.params().dt),
      spin_step_(config.spin_step) {
  const double phi_max = robot.params().max_steer;
  const int n = config.steer_samples;
  for (int i = 0; i < n; ++i) steer_angles_.push_back(n == 1 ? 0.0 : -phi_max + 2.0 * phi_max * i / (n - 1));
  for (int k = 0; k < config.parallel_directions; ++k)
    parallel_directions_.push_back(normalize_angle(kTwoPi * k / config.parallel_directions));
}

void MotionPrimitives::expand(Mode mode, const Pose& pose, const std::optional<Motion>& previous,
                              std::vector<MotionPiece>& out) const {
  out.clear();
  switch (mode) {
    case Mode::ackermann:
    case Mode::lateral: steered(mode, pose, out); break;
    case Mode::parallel: parallel(pose, previous, out); break;
    case Mode::spin:
      out.push_back(MotionPiece::spin(robot_, pose, spin_step_));
      out.push_back(MotionPiece::spin(robot_, pose, -spin_step_));
      break;
  }
}

void MotionPrimitives::steered(Mode mode, const Pose& pose, std::vector<MotionPiece>& out) const {
  for (int direction : {1, -1})
    for (double phi : steer_angles_) out.push_back(MotionPiece::steered(robot_, mode, pose, direction, phi, step_));
}

void MotionPrimitives::parallel(const Pose& pose, const std::optional<Motion>& previous,
                                std::vector<MotionPiece>& out) const {
  const bool rolling = previous && previous->mode == Mode::parallel;
  for (double psi : parallel_directions_) {
    if (rolling && std::abs(angle_difference(psi, previous->steer)) > max_direction_change_ + 1e-9) continue;
    out.push_back(MotionPiece::parallel(pose, psi, 0.0, step_));
  }
}

bool piece_is_free(const World& world, const MotionPiece& piece) {
  const double sweep = (piece.translates ? piece.length() : 0.0) +
                       std::abs(piece.yaw_rate * piece.length()) * world.robot().circumscribed_radius();
  const FootprintChecker& footprint = world.footprint();
  // No point of the footprint moves farther than `sweep` during the piece.
  if (footprint.certainly_free_within(piece.start, sweep)) return true;
  const int checks = std::max(1, static_cast<int>(std::ceil(sweep / world.map().resolution() - 1e-9)));
  // The end first: a step into an obstacle usually collides there, and is then rejected in one check.
  if (!footprint.is_free(piece.end())) return false;
  for (int k = 1; k < checks; ++k)
    if (!footprint.is_free(piece.pose_at(piece.length() * k / checks))) return false;
  return true;
}

}  // namespace quadsteer
