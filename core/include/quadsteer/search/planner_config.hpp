// Every tunable of the planner, with its default next to it (paper Table II for the cost weights).
// Documented field by field in docs/planner.md; scenario files set them under "planner".
#pragma once

#include <optional>
#include <vector>

#include "quadsteer/kinematics/cost.hpp"
#include "quadsteer/kinematics/robot.hpp"

namespace quadsteer {

/// How inter-modal (mode-switch) successors are generated.
enum class ModeSelection {
  all,        ///< switch to every other enabled mode at every node
  heuristic,  ///< only toward modes the goal's relative pose and the local free space make useful
};

/// Which heuristic orders the search. Either way every node also gets the admissible bound, which prunes it
/// against the incumbent (search/heuristic.hpp).
enum class HeuristicKind {
  paper,       ///< the paper's h = max(h_2D, min_m' [ℓ_curve(m') + C_switch·[m≠m']]), ℓ the curve's length
  cost,        ///< the same formula with each curve priced by the cost model (its cheapest word) instead of its length
  admissible,  ///< the admissible bound itself, with weight 1: plain A*, whose converged result is a reference optimum
};

/// What the planner minimises (docs/planner.md, "Planning for time").
enum class Objective {
  cost,  ///< the paper's extended g(n), in metres (PathMetrics::cost)
  time,  ///< the time to drive the path as planned, stopping at every cusp, switch and change of input: the
         ///< trajectory's raw_execution_time (PathMetrics::drive_time, kinematics/drive_time.hpp) [s]
};

/// "cost" or "time", as scenario files and results name it.
inline const char* objective_name(Objective objective) { return objective == Objective::time ? "time" : "cost"; }

struct PlannerConfig {
  Objective objective = Objective::cost;
  /// The v_max driving times are taken at (the time objective, PathMetrics::drive_time); the robot's v_ref when
  /// absent. plan_scenario sets it to the scenario's trajectory.v_max, so that a plan's time is its trajectory's.
  std::optional<double> drive_speed;
  std::vector<Mode> modes{Mode::ackermann, Mode::lateral, Mode::parallel};
  /// "all" by default: with the incumbent and its bound pruning the search, offering every switch finds cheaper
  /// paths than the paper's selective rule at about the same cost (docs/planner.md, "Mode selection").
  ModeSelection mode_selection = ModeSelection::all;
  HeuristicKind heuristic = HeuristicKind::paper;
  CostWeights weights;
  /// Weighted A*: f = g + w·h (as PythonRobotics' H_COST). The paper's h counts length while the cost charges
  /// steering and reversing too, so w > 1 keeps the search from flooding; the incumbent and the admissible bound
  /// decide how much cheaper a path can still be. The "admissible" heuristic always uses w = 1.
  double heuristic_weight = 1.5;
  /// While a search has found no path, its weight rises: to the mean of heuristic_weight and this at 10 % of
  /// max_expansions, to this at 25 % (a search that needs that long is in a maze, where h underestimates most).
  double heuristic_weight_max = 3.0;
  /// With several modes, also search the start mode alone — exactly as that search runs on its own, but ending
  /// once it cannot beat the multi-modal path — and return its path when it is cheaper: the result is then never
  /// costlier than the single-mode search's (docs/planner.md, "Never costlier than one mode").
  bool single_mode_search = true;

  double xy_resolution = 0.1;           ///< closed-set cell size [m]
  int theta_bins = 72;                  ///< closed-set heading bins over 2π
  int steer_samples = 5;                ///< steer angles from −φmax to φmax (ackermann, lateral)
  int parallel_directions = 16;         ///< travel directions over the full circle (parallel)
  double spin_step = deg_to_rad(5.0);   ///< heading change of one spin step [rad]

  double analytic_expansion_distance = 5.0;  ///< try terminal connections within this of the goal [m]
  double analytic_expansion_ratio = 3.5;     ///< and every ⌊h/ratio⌋ expansions farther out (as Nav2)
  int connection_curves = 1;                 ///< cheapest Reeds–Shepp words tried per mode in a connection (1–4)

  /// After a search finds its first path E expansions after its weight last rose (or after its start), it expands
  /// at most max(improvement_ratio·E, improvement_min_expansions) more nodes. 0 and 0: stop at the first path.
  double improvement_ratio = 2.0;
  int improvement_min_expansions = 0;
  /// Stop as soon as the path is proved within this fraction of the best possible: (cost − lower bound) / cost
  /// ≤ max_gap, the lower bound being the least g + admissible bound over the open nodes (docs/planner.md,
  /// "The proven gap"). 0: never stop for it. The improvement budget still applies.
  double max_gap = 0.0;

  /// Re-connect stretches of the searched path with the modes' cheapest curves where that is cheaper and free
  /// (refine/refinement.hpp; docs/planner.md, "Refinement"), each curve replacing at most refine_reach metres.
  bool refine = true;
  double refine_reach = 6.0;

  /// How far the planned motion keeps the footprint from every obstacle and the map border [m]: plan_scenario plans in
  /// a World whose robot is grown by it on every side (planning_robot), and where no path keeps it (or the start or the
  /// goal lacks it), in the true one (PlanResult::clearance says which). HybridAStar plans in the World it is given and ignores it. A robot
  /// that drives the plan needs a few centimetres (docs/tracking.md); 0, the default, lets the path touch.
  double clearance = 0.0;

  int max_expansions = 200000;    ///< budget per search: expanded nodes
  double time_limit_ms = 5000.0;  ///< budget of the whole plan() call: wall-clock time
  int trace_limit = 20000;        ///< most expanded nodes recorded by a traced plan
};

/// Whether the search's own g, dominance and pruning are in seconds: the time objective's reference search (plain
/// A* on time, heuristic "admissible"). Under "time" with the paper's or the cost heuristic the search runs as the
/// cost's and keeps the fastest of the paths it finds besides (docs/planner.md, "Planning for time").
inline bool searches_in_seconds(const PlannerConfig& config) {
  return config.objective == Objective::time && config.heuristic == HeuristicKind::admissible;
}

}  // namespace quadsteer
