// One run of the Hybrid A* search loop over a set of modes (internal to the planner: planner.hpp is the API).
// The loop is the paper's Algorithm 1 returning the cheapest path found, not the first:
//
//   open ← {start};  best ← +∞
//   while open not empty and no budget is spent and some open node could beat best and the rival:
//       n ← pop min f;  skip it if g(n) + bound(n) ≥ best            (it cannot lead to a cheaper path)
//       if n may connect: for each curve to the goal, cheapest first, while g(n) + cost < best:
//                             if the curve is free: best ← path(n) + curve; stop trying
//       close n;  push its intra- and inter-modal successors whose g + bound < best
//   the open list ran empty with best < +∞: converged (no open node could lead to a cheaper path)
#pragma once

#include <chrono>
#include <limits>
#include <optional>
#include <vector>

#include "quadsteer/heuristic.hpp"
#include "quadsteer/path.hpp"
#include "quadsteer/planner.hpp"
#include "quadsteer/search/primitives.hpp"

namespace quadsteer::search {

struct SearchSetup {
  const World& world;
  const PlannerConfig& config;
  std::vector<Mode> modes;  ///< the modes this search may use
  Heuristic::Distances distances;  ///< to the request's goal; shared by a plan's searches
  const MotionPrimitives& primitives;
  const PlanRequest& request;
  std::chrono::steady_clock::time_point deadline;
  bool record_trace = false;
  /// The cost of a path the plan already has from another search (+inf: none). The search then also ends as
  /// soon as no open node could lead to a cheaper path than it: everything it does until then is exactly what
  /// it would do on its own, so any path it would have found cheaper than this, it finds.
  double rival_cost = std::numeric_limits<double>::infinity();
};

struct SearchOutcome {
  SearchReport report;
  std::vector<PathElement> elements;  ///< the cheapest path's elements, when report.found
  std::vector<TraceNode> trace;
};

SearchOutcome run_search(const SearchSetup& setup);

}  // namespace quadsteer::search
