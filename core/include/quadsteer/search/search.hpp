// One run of the Hybrid A* search loop over a set of modes (internal to the planner: planner.hpp is the API).
// The loop is the paper's Algorithm 1 returning the cheapest path found, not the first:
//
//   open ← {start};  best ← the seed's cost if given, else +∞
//   while open not empty and no budget is spent:
//       n ← pop min f;  skip it if g(n) + bound(n) ≥ best            (it cannot lead to a cheaper path)
//       if n may connect: for each curve to the goal, cheapest first, while g(n) + cost < best:
//                             if the curve is free: best ← path(n) + curve; stop trying
//       close n;  push its intra- and inter-modal successors whose g + bound < best
//   the open list ran empty with best < +∞: converged (no open node could lead to a cheaper path)
#pragma once

#include <chrono>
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
  ObstacleDistance& obstacle_distance;  ///< to the request's goal; shared by a plan's searches
  const MotionPrimitives& primitives;
  const PlanRequest& request;
  std::chrono::steady_clock::time_point deadline;
  bool record_trace = false;
};

/// A path found elsewhere that this search must beat: its cost and the expansions it took to find.
struct Seed {
  double cost = 0.0;
  int first_expansions = 0;
};

struct SearchOutcome {
  SearchReport report;
  std::vector<PathElement> elements;  ///< the cheapest path's elements, when report.found
  std::vector<TraceNode> trace;
};

SearchOutcome run_search(const SearchSetup& setup, const std::optional<Seed>& seed);

}  // namespace quadsteer::search
