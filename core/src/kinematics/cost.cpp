#include "quadsteer/kinematics/cost.hpp"

#include <cmath>

namespace quadsteer {

CostTerms& CostTerms::operator+=(const CostTerms& o) {
  length += o.length;
  reverse += o.reverse;
  steer += o.steer;
  steer_change += o.steer_change;
  direction_change += o.direction_change;
  mode_switch += o.mode_switch;
  return *this;
}

CostModel::CostModel(const CostWeights& weights, const Robot& robot, const std::optional<double>& drive_speed)
    : weights_(weights),
      step_length_(robot.step_length()),
      switch_cost_(robot.switch_cost(false)),
      start_switch_cost_(robot.switch_cost(true)),
      drive_limits_(quadsteer::drive_limits(robot, drive_speed)) {}

CostTerms CostModel::piece_terms(const MotionPiece& piece, const std::optional<Motion>& previous) const {
  const Motion& m = piece.motion;
  const bool steers = m.mode == Mode::ackermann || m.mode == Mode::lateral;
  const bool has_direction = m.mode != Mode::spin;
  const double steps = m.length / step_length_;
  CostTerms t;
  t.length = m.length;
  // Only Ackermann has a preferred sense of travel (the body's front); sideways motion is symmetric.
  if (m.mode == Mode::ackermann && m.direction < 0) t.reverse = weights_.reverse * steps;
  if (steers) t.steer = weights_.steer * std::abs(m.steer) * steps;
  if (m.mode == Mode::parallel) t.steer_change = weights_.steer_change * std::abs(piece.course_rate * m.length);
  if (previous && previous->mode == m.mode) {
    const double start_steer = piece.relative_course_at(0.0);
    const double change = m.mode == Mode::parallel ? std::abs(angle_difference(start_steer, previous->steer))
                                                   : std::abs(m.steer - previous->steer);
    t.steer_change += weights_.steer_change * change;
    if (has_direction && previous->direction != m.direction) t.direction_change = weights_.direction_change;
  }
  return t;
}

}  // namespace quadsteer
