// Internal header: not installed, not part of the API (docs/packaging.md, "Public and internal headers").
// The Hybrid A* search loop over a set of modes (internal to the planner: plan/planner.hpp is the API), returning
// the cheapest path found, not the first (the paper's Algorithm 1 with an incumbent):
//
//   open ← {start};  best ← +∞
//   while open not empty and no budget is spent:
//       n ← pop min f;  skip it if g(n) + bound(n) ≥ best            (it cannot lead to a cheaper path)
//       close n
//       if n may connect: for each curve to the goal, cheapest first, while g(n) + cost < best:
//                             if the curve is free: best ← path(n) + curve; stop trying
//       push its intra- and inter-modal successors whose g + bound < best
//   the open list ran empty with best < +∞: converged (no open node could lead to a cheaper path); the
//   single-mode search also converges once no open node can beat the other search's path
//
// A plan with several modes runs two such searches side by side, one expansion each in turn (run_searches):
// the multi-modal one and the start mode alone. Each sees the other's cheapest path so far.
//
// Under the time objective the loop is the same and expands the same nodes; every node also carries its clock (the
// time at rest there), each connection the cost accepts is timed, each mode's quickest word is tried too, and the
// fastest path found is returned beside the cheapest, with a lower bound on the time of any path the search could
// have found (docs/planner.md, "Planning for time"). With the admissible heuristic it is plain A* on time instead.
#pragma once

#include <chrono>
#include <limits>
#include <optional>
#include <vector>

#include "quadsteer/path/path.hpp"
#include "quadsteer/search/heuristic.hpp"
#include "quadsteer/search/plan_request.hpp"
#include "quadsteer/search/primitives.hpp"
#include "quadsteer/search/search_report.hpp"

namespace quadsteer::search {

/// How a search uses what the plan's other search has found.
enum class Role {
  alone,        ///< nothing: the only search of the plan
  main,         ///< the multi-modal search: prunes with the other's path too (nothing dearer can be returned), and
                ///< grows greedier once the other has found a path and it has not in as many expansions
  single_mode,  ///< the start mode alone: runs exactly as alone, but ends as soon as no open node could lead to a
                ///< path cheaper than the other's, so any path cheaper than that which it would find alone, it finds
};

struct SearchSetup {
  const World& world;
  const PlannerConfig& config;
  std::vector<Mode> modes;         ///< the modes this search may use
  Heuristic::Distances distances;  ///< to the request's goal; shared by a plan's searches
  const MotionPrimitives& primitives;
  const PlanRequest& request;
  std::chrono::steady_clock::time_point deadline;
  bool record_trace = false;
  Role role = Role::alone;
};

struct SearchOutcome {
  SearchReport report;
  std::vector<PathElement> elements;  ///< the cheapest path's elements, when report.found
  /// Under the time objective searched by cost: the fastest path's elements (possibly the cheapest one's), when
  /// report.found; empty otherwise.
  std::vector<PathElement> fastest_elements;
  std::vector<TraceNode> trace;
  std::vector<TraceGenerated> trace_generated;    ///< with the trace: the nodes added to the open list, in order
  std::vector<TraceConnection> trace_connections;  ///< with the trace: each new cheapest path's connection
};

/// One search on its own.
SearchOutcome run_search(const SearchSetup& setup);

/// The main search and the single-mode one, side by side.
struct SearchPair {
  SearchOutcome main;
  SearchOutcome single_mode;
};
SearchPair run_searches(const SearchSetup& main, const SearchSetup& single_mode);

}  // namespace quadsteer::search
