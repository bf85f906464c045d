// Intra-modal motion primitives (paper, "Multi-Modal State Representation", Fig. 2): the Δs = v_ref·Δt
// steps each mode can take from a node, and the footprint check along a step.
#pragma once

#include <optional>
#include <vector>

#include "quadsteer/motion.hpp"
#include "quadsteer/planner_config.hpp"
#include "quadsteer/world.hpp"

namespace quadsteer {

class MotionPrimitives {
 public:
  MotionPrimitives(const Robot& robot, const PlannerConfig& config);

  /// The steps of `mode` from `pose`; `previous` is the motion that arrived there in the same mode
  /// (parallel limits its direction change per step to φ̇max·Δt), nullopt at rest.
  void expand(Mode mode, const Pose& pose, const std::optional<Motion>& previous,
              std::vector<MotionPiece>& out) const;

 private:
  void steered(Mode mode, const Pose& pose, std::vector<MotionPiece>& out) const;
  void parallel(const Pose& pose, const std::optional<Motion>& previous, std::vector<MotionPiece>& out) const;

  Robot robot_;
  double step_;
  std::vector<double> steer_angles_;
  std::vector<double> parallel_directions_;
  double max_direction_change_;
  double spin_step_;
};

/// Whether the footprint stays free along a piece, sampled so that no point of the footprint moves
/// more than the map resolution between two checks. The piece's start is assumed checked already.
bool piece_is_free(const World& world, const MotionPiece& piece);

}  // namespace quadsteer
