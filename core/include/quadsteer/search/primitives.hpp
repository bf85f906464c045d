// Internal header, installed because a public header includes it: not part of the stable API (docs/packaging.md).
// Intra-modal motion primitives (paper, "Multi-Modal State Representation", Fig. 2): the Δs = v_ref·Δt
// steps each mode can take from a node, and the footprint check along a step.
// A step does not depend on where its node is, only on the mode (and, for parallel, on the direction the
// wheels already roll in): each is built once per search in the frame of a node at the origin, with the
// poses that check it, and placed at a node by rotation (OrientedPose::place) — one sincos per node.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "quadsteer/kinematics/motion.hpp"
#include "quadsteer/search/planner_config.hpp"
#include "quadsteer/world/world.hpp"

namespace quadsteer {

/// One step in the frame of the node it leaves.
struct Primitive {
  MotionPiece local;  ///< the step from the origin pose (0, 0, 0)
  /// Poses along the step relative to the node: the end first, then the k-th of n equally spaced ones
  /// (k = 1 … n−1), spaced as piece_is_free spaces them: the halving points of the step's collision certificate.
  std::vector<OrientedPose> checks;
  double sweep = 0.0;  ///< no point of the footprint moves farther than this during the step [m]
  PieceInput drive_input;  ///< what the time objective's clock needs of it (DriveTimer::input_of)

  /// The step from `node`, as the path records it.
  MotionPiece placed_at(const OrientedPose& node) const;
  /// Where the step ends from `node`.
  OrientedPose end_from(const OrientedPose& node) const { return node.place(checks.front()); }
};

/// The collision-check poses MotionPrimitives would sample over a map of `map_resolution` (the scenario reader
/// refuses a set-up above limits::kMaxPrimitiveChecks before building anything).
long long primitive_check_count(const RobotParams& robot, const PlannerConfig& config, double map_resolution);
/// Why `count` checks are too many, or "" when they are not.
std::string primitive_check_problem(long long count);

class MotionPrimitives {
 public:
  /// The samples along each step are spaced by the world's map resolution. Throws std::invalid_argument when
  /// they would exceed limits::kMaxPrimitiveChecks.
  MotionPrimitives(const World& world, const PlannerConfig& config);

  /// The steps of `mode` from a node; `previous` is the motion that arrived there in the same mode
  /// (parallel limits its direction change per step to φ̇max·Δt), nullopt at rest.
  void expand(Mode mode, const std::optional<Motion>& previous, std::vector<const Primitive*>& out) const;

 private:
  double max_direction_change_;
  std::array<std::vector<Primitive>, kModeCount> by_mode_;
};

/// How far any point of the footprint can travel during a piece [m]: the centre's path plus the rotation swept at
/// the circumscribed radius.
double footprint_travel(const MotionPiece& piece, double circumscribed_radius);

/// Whether the footprint stays free all along `step` placed at `node` — at every pose, not only at samples: each
/// interval between two poses is certified by their clearances or by the hull of their footprints (exact for a
/// straight move), else halved, the step's table of poses serving as the halving points (docs/collision.md,
/// "Between samples"). The node's own pose is assumed free; `node_clearance` is
/// footprint.clearance_lower_bound(node), computed once per node for all its steps.
bool step_is_free(const FootprintChecker& footprint, const Primitive& step, const OrientedPose& node,
                  double node_clearance);
bool step_is_free(const FootprintChecker& footprint, const Primitive& step, const OrientedPose& node);

/// Whether the footprint stays free all along a piece, certified as step_is_free certifies a step, halving at
/// the poses k/n of the way, n the count that keeps every footprint point within a map cell between two of them.
/// The piece's start is assumed free.
bool piece_is_free(const World& world, const MotionPiece& piece);

}  // namespace quadsteer
