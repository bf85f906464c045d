#include "quadsteer/cost.hpp"

#include <cmath>

namespace quadsteer {

CostModel::CostModel(const CostWeights& weights, const Robot& robot)
    : weights_(weights),
      step_length_(robot.step_length()),
      switch_cost_(robot.switch_cost(false)),
      start_switch_cost_(robot.switch_cost(true)) {}

double CostModel::piece_cost(const MotionPiece& piece, const std::optional<Motion>& previous) const {
  const Motion& m = piece.motion;
  const bool steers = m.mode == Mode::ackermann || m.mode == Mode::lateral;
  const bool has_direction = m.mode != Mode::spin;
  double per_step = 0.0;
  // Only Ackermann has a preferred sense of travel (the body's front); sideways motion is symmetric.
  if (m.mode == Mode::ackermann && m.direction < 0) per_step += weights_.reverse;
  if (steers) per_step += weights_.steer * std::abs(m.steer);
  double cost = m.length + per_step * (m.length / step_length_);
  if (m.mode == Mode::parallel) cost += weights_.steer_change * std::abs(piece.course_rate * m.length);
  if (previous && previous->mode == m.mode) {
    const double start_steer = piece.relative_course_at(0.0);
    const double change = m.mode == Mode::parallel ? std::abs(angle_difference(start_steer, previous->steer))
                                                   : std::abs(m.steer - previous->steer);
    cost += weights_.steer_change * change;
    if (has_direction && previous->direction != m.direction) cost += weights_.direction_change;
  }
  return cost;
}

}  // namespace quadsteer
