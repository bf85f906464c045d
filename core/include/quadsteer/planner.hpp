// The multi-modal Hybrid A* planner (paper, "Methodology", Algorithm 1) over the 4-D state (x, y, θ, m).
// The single-mode baseline is the same search with modes = [ackermann]: one search loop serves both.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "quadsteer/heuristic.hpp"
#include "quadsteer/path.hpp"
#include "quadsteer/planner_config.hpp"
#include "quadsteer/search/primitives.hpp"
#include "quadsteer/world.hpp"

namespace quadsteer {

enum class FailureReason { none, start_in_collision, goal_in_collision, out_of_map, no_path, budget_exhausted };

std::string_view reason_name(FailureReason reason);

/// An expanded search node, for teaching views; `parent` indexes the same trace (−1 for the root).
struct TraceNode {
  Pose pose;
  Mode mode = Mode::ackermann;
  int parent = -1;
};

struct PlanResult {
  bool success = false;
  FailureReason reason = FailureReason::none;
  Path path;           ///< the path when successful
  int expansions = 0;  ///< nodes taken from the open list and expanded
  double time_ms = 0.0;  ///< wall time of the whole plan() call: set-up, search and the path [ms]
  std::vector<TraceNode> trace;  ///< expanded nodes in order (only when requested, capped by trace_limit)
};

struct PlanRequest {
  Pose start;
  Mode start_mode = Mode::ackermann;
  Pose goal;
  std::optional<Mode> goal_mode;  ///< when set, the path must end in this mode
  bool record_trace = false;
};

class HybridAStar {
 public:
  /// `world` must outlive the planner. Throws std::invalid_argument for an unusable configuration.
  HybridAStar(const World& world, const PlannerConfig& config);

  PlanResult plan(const PlanRequest& request) const;

  const PlannerConfig& config() const { return config_; }
  const World& world() const { return world_; }

 private:
  /// `config`, or std::invalid_argument when it is unusable (checked before the members below are built).
  static const PlannerConfig& valid(const PlannerConfig& config);

  const World& world_;
  PlannerConfig config_;
  CentreGrid centres_;            ///< the 2-D heuristic's grid, shared by every plan
  MotionPrimitives primitives_;  ///< the steps of every mode with their collision samples, shared likewise
};

}  // namespace quadsteer
