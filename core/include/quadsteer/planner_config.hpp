// Every tunable of the planner, with its default next to it (paper Table II for the cost weights).
// Documented field by field in docs/planner.md; scenario files set them under "planner".
#pragma once

#include <vector>

#include "quadsteer/robot.hpp"

namespace quadsteer {

/// How inter-modal (mode-switch) successors are generated.
enum class ModeSelection {
  all,        ///< switch to every other enabled mode at every node
  heuristic,  ///< only toward modes the goal's relative pose and the local free space make useful
};

/// Which heuristic drives the search.
enum class HeuristicKind {
  paper,       ///< the paper's h = max(h_2D, min_m' [h_curve(m') + C_switch·[m≠m']])
  admissible,  ///< only terms that never overestimate a multi-modal path's cost (docs/planner.md)
};

/// Per-step weights of the extended g(n) (paper eq. for g(n), Table II).
struct CostWeights {
  double reverse = 2.0;           ///< C_reverse, per step driven with d = −1
  double steer = 1.0;             ///< C_steer, times |φ| [rad] per step
  double steer_change = 1.0;      ///< C_steer-change, times |Δφ| [rad] between consecutive steps
  double direction_change = 1.0;  ///< C_direction-change, once per change of d
};

struct PlannerConfig {
  std::vector<Mode> modes{Mode::ackermann, Mode::lateral, Mode::parallel};
  ModeSelection mode_selection = ModeSelection::heuristic;
  HeuristicKind heuristic = HeuristicKind::paper;
  CostWeights weights;
  /// Weighted A*: f = g + w·h (as PythonRobotics' H_COST). The paper's cost charges steering at up to
  /// 2.6× the length while its heuristic counts length only, so w = 1 floods the search; with w the path
  /// costs at most w × the optimum for an admissible h. The "admissible" heuristic always uses w = 1.
  double heuristic_weight = 2.0;

  double xy_resolution = 0.1;           ///< closed-set cell size [m]
  int theta_bins = 72;                  ///< closed-set heading bins over 2π
  int steer_samples = 5;                ///< steer angles from −φmax to φmax (ackermann, lateral)
  int parallel_directions = 16;         ///< travel directions over the full circle (parallel)
  double parallel_heading_tolerance = deg_to_rad(1.0);  ///< parallel curve allowed within this [rad]
  double spin_step = deg_to_rad(5.0);   ///< heading change of one spin step [rad]

  double analytic_expansion_distance = 5.0;  ///< try terminal connections within this of the goal [m]
  double analytic_expansion_ratio = 3.5;     ///< and every ⌈h/ratio⌉ expansions farther out (as Nav2)

  int max_expansions = 200000;
  double time_limit_ms = 5000.0;
  int trace_limit = 20000;  ///< most expanded nodes recorded by a traced plan
};

}  // namespace quadsteer
