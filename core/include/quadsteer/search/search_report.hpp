// What one run of the search reports: how many nodes it expanded, what it found and what stopped it; the plan
// facade (plan/planner.hpp) returns one for each of its searches.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "quadsteer/kinematics/geometry.hpp"
#include "quadsteer/kinematics/robot.hpp"

namespace quadsteer {

/// What ended a search that had not run out of nodes to expand.
enum class StopCause {
  none,         ///< nothing: the open list ran empty (every node that could lead to a cheaper path was expanded)
  improvement,  ///< the improvement budget after the first path (planner.improvement_*)
  gap,          ///< the path was proved within planner.max_gap of the best possible
  expansions,   ///< planner.max_expansions
  time,         ///< planner.time_limit_ms (the only cause that depends on the machine's speed)
  cancelled,    ///< the request's cancel check (PlanRequest::cancel)
};

std::string_view stop_name(StopCause cause);

/// An expanded search node, for teaching views; `parent` indexes the same trace (−1 for the root).
struct TraceNode {
  Pose pose;
  Mode mode = Mode::ackermann;
  int parent = -1;
};

/// A node the search added to its open list, for teaching views (docs/result-format.md, "trace_generated"). Step k
/// is the search after k expansions: the closed set is trace[0 … k−1], and this node is open at step k when
/// by < k and (left == −1 or left > k).
struct TraceGenerated {
  Pose pose;
  Mode mode = Mode::ackermann;
  int by = -1;        ///< the trace index of the expansion that generated it; −1 for the start node
  int expanded = -1;  ///< its own trace index once expanded; −1 when it never was (within the trace)
  int left = -1;      ///< the first step at which it is no longer open; −1 when it still was at the end
};

/// A terminal connection that gave the search a new cheapest path (docs/planner.md, "Terminal connection").
struct TraceConnection {
  int expansion = -1;        ///< the trace index of the expansion whose node connected
  Mode mode = Mode::ackermann;  ///< the connecting curve's mode (the node's own when it lies in the goal region)
  std::string word;          ///< the curve's word ("L+S+R-", "S", "spin"); empty when the node lies in the goal region
  double cost = 0.0;         ///< the path's search cost: the node's g plus the connection's
  std::vector<Pose> points;  ///< the curve sampled along its pieces; empty when the node lies in the goal region
};

/// What one search did. A plan runs one search, or two with the single-mode search (PlanResult::single_mode).
struct SearchReport {
  std::vector<Mode> modes;  ///< the modes this search used
  int expansions = 0;
  bool found = false;         ///< it found a path
  int first_expansions = 0;   ///< expansions when it found its first path
  double first_cost = 0.0;    ///< that path's cost (search cost, as g + connection)
  double best_cost = 0.0;     ///< its cheapest path's cost
  StopCause stopped_by = StopCause::none;
  /// The search ended because no open node could lead to a path cheaper than the incumbent (for the
  /// single-mode search: than the multi-modal path, if that is cheaper): within the search's discretization
  /// (closed cells are final, as in every Hybrid A*) nothing cheaper was left to find.
  bool converged = false;
  /// No path this search could still have found costs less (the least g + bound over the open nodes at the
  /// end, or the incumbent's cost when that is less; for the main search also the single-mode search's path,
  /// which it pruned against). +inf when nothing was found and nothing is left; 0 when nothing was searched.
  double lower_bound = 0.0;
};

}  // namespace quadsteer
