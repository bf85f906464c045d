// Refinement of a planned path after the search (docs/planner.md, "Refinement"): the paper's future work, "sequence
// optimization methods for refining mode transition decisions". The search's path is a chain of short lattice steps
// that switch modes and reverse only where a cell of the lattice allowed it; refinement re-connects stretches of it
// with each enabled mode's cheapest analytic curve, so that a switch or a cusp moves to where it costs least, short
// segments between two of them disappear, and zig-zags of sampled steer angles become arcs at full lock and lines.
//
// It is a shortest path over the path's own element ends (anchors), in order: from each anchor, follow the path's
// next element, or jump to a later anchor within `reach` metres of travel by one curve of any enabled mode (with the
// switches that needs), if that curve is collision-free (certified between samples as the search certifies its
// steps). One label per anchor and mode, the cheapest, carries its last motion for the next junction's cost; the
// result is kept only when the cost evaluated on the whole path falls, so it never raises the cost. It keeps the
// start, the end pose and mode, and every check of the planner (plan/path_check.hpp runs on the result).
#pragma once

#include <optional>
#include <vector>

#include "quadsteer/common/deadline.hpp"
#include "quadsteer/curves/modal_curve.hpp"
#include "quadsteer/path/path.hpp"
#include "quadsteer/world/world.hpp"

namespace quadsteer {

struct RefinementOptions {
  std::vector<Mode> modes;  ///< the modes a curve may use
  double reach = 6.0;       ///< the most path travel one curve replaces [m]
  int passes = 3;           ///< rounds over the refined path, while a round still lowers the cost
  /// Lower the driving time (PathMetrics::drive_time, at the cost model's drive limits) instead of the cost.
  bool for_time = false;
};

/// What refinement did, for the result (docs/result-format.md, "refinement").
struct RefinementReport {
  bool ran = false;
  int passes = 0;          ///< rounds run (the last one found nothing more, unless it hit `passes`)
  int replaced = 0;        ///< stretches of the path replaced by one curve, over all rounds
  int curves_checked = 0;  ///< candidate curves collision-checked
  double cost_before = 0.0;
  double cost_after = 0.0;
  double drive_time_before = 0.0;  ///< [s]
  double drive_time_after = 0.0;
  int switches_before = 0, switches_after = 0;
  int reversals_before = 0, reversals_after = 0;
  bool stopped_by_time = false;  ///< the plan's time limit ended it: the path is the searched one
  double time_ms = 0.0;
};

/// The refined path, or `path` itself when no round lowers its cost (its driving time, with options.for_time). It ends where `path` ends, in `end_mode` when
/// set (the goal's mode), else in any mode. Throws TimeLimitReached once `deadline` has passed (checked between
/// anchors): the caller keeps the unrefined path then.
Path refine_path(const Path& path, const World& world, const ModalConnector& curves, const CostModel& cost,
                 const std::optional<Mode>& end_mode, const RefinementOptions& options, RefinementReport& report,
                 const Deadline& deadline = {});

}  // namespace quadsteer
