// Internal header, installed because a public header includes it: not part of the stable API (docs/packaging.md).
// The search heuristics (paper, "Cost and Heuristic Functions"). Every node gets two values:
//   order  what the search sorts by, one of
//          paper       h = max(h_2D, min_m' [ℓ_curve(m') + C_switch·[m ≠ m']] + C_switch·[goal mode set, m' ≠ it])
//                      with ℓ_curve the length of mode m''s shortest analytic curve to the goal (the paper's formula)
//          cost        the same with the curve priced by the cost model (its cheapest Reeds–Shepp word)
//          admissible  the bound below
//   bound  an admissible lower bound on the cost of any remaining path, from the distance still to cover
//          (straight and around obstacles), the heading still to turn priced at the cheapest turning rate, and
//          the switches that must happen (derivation: docs/planner.md); the search prunes against the incumbent
//          with it, whichever order it uses.
// h_2D (order) and the bound's grid distance are Dijkstras from the goal region over a grid of xy_resolution
// cells, with diagonal steps of √2 and of 1 cell respectively, computed lazily.
#pragma once

#include <array>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "quadsteer/curves/modal_curve.hpp"
#include "quadsteer/path/goal.hpp"
#include "quadsteer/search/planner_config.hpp"
#include "quadsteer/world/world.hpp"

namespace quadsteer {

/// The cells of side `cell_size` that could hold the robot's centre: a cell is blocked only when no valid
/// centre can lie in it (an upper bound of its centre's clearance is at most the inscribed radius minus the
/// cell's half-diagonal). Depends on the world only, so a planner builds it once for all its plans.
/// Cells are stored row by row with a ring of blocked cells around the grid (a row is stride() = cols + 2
/// long), so the eight neighbours of any grid cell are at fixed offsets and inside the array.
class CentreGrid {
 public:
  /// Throws TimeLimitReached once `deadline` has passed (checked row by row).
  CentreGrid(const World& world, double cell_size, const Deadline& deadline = {});

  double cell_size() const { return cell_; }
  const Vec2& origin() const { return origin_; }
  int cols() const { return cols_; }
  int rows() const { return rows_; }
  int stride() const { return cols_ + 2; }
  /// 1 for a blocked cell or the surrounding ring, 0 for a cell that may hold a centre; bordered layout.
  const std::vector<std::uint8_t>& blocked() const { return blocked_; }
  /// Bordered-layout index of the grid cell holding `p`, or −1 outside the grid.
  int index_of(const Vec2& p) const;

 private:
  double cell_;
  Vec2 origin_;
  int cols_ = 0, rows_ = 0;
  std::vector<std::uint8_t> blocked_;
};

/// How a diagonal step between grid cells is counted.
enum class GridMetric {
  octile,     ///< √2 cells: the 8-connected approximation of Euclidean distance (the paper's h_2D)
  chebyshev,  ///< 1 cell: never more than the length of any path through the cells, less one cell (a bound)
};

/// Obstacle-aware distance to the goal ignoring kinematics: an 8-connected Dijkstra from the goal region's
/// cells over the unblocked cells of a CentreGrid, settled lazily as far as queries reach. Every edge is at
/// least one cell long, so a bucket queue with one-cell-wide buckets (Dial's algorithm) is exact: no cell in a
/// bucket can improve another in the same bucket, so each bucket is final when its turn comes.
class ObstacleDistance {
 public:
  /// The sources are the goal's cell and every unblocked cell whose centre lies within `radius` plus half a
  /// cell diagonal of the goal: every cell that can hold the end of a path ending within `radius` of it.
  /// Settling stops with TimeLimitReached once `deadline` has passed (checked between rings of equal distance,
  /// which leaves the state as it was before that ring: asking again goes on from there).
  ObstacleDistance(const CentreGrid& grid, const Vec2& goal, double radius, GridMetric metric = GridMetric::octile,
                   const Deadline& deadline = {});

  /// Grid distance [m] from the cell holding `p` to the nearest source; +inf when unreachable.
  double operator()(const Vec2& p);
  double cell_size() const { return grid_.cell_size(); }

 private:
  /// kOpen: not reached yet (its distance_ entry is unset); kReached: a tentative distance is set. Whether a cell
  /// is blocked is the CentreGrid's to say.
  enum CellState : std::uint8_t { kOpen = 0, kSettled = 1, kReached = 2 };
  struct FreeDeleter {
    void operator()(std::uint8_t* p) const { std::free(p); }
  };

  void add_source(int index);
  void settle_until(int index);

  const CentreGrid& grid_;
  Deadline deadline_;
  std::array<int, 8> neighbour_offsets_;  ///< the 4 straight neighbours, then the 4 diagonal ones
  std::array<double, 8> step_lengths_;    ///< in cells, in the same order
  /// In cells (× cell size on the way out); bordered layout. Left uninitialised and written only where a cell
  /// is reached: a plan touches the part of a large map its search needs, not all of it (a 256 m street map at
  /// 0.1 m is 6.6 M cells, 52 MB a table, which filling took most of a short plan's time).
  std::unique_ptr<double[]> distance_;
  /// CellState per cell, from calloc: zero (kOpen) pages the system maps only where a cell is written.
  std::unique_ptr<std::uint8_t[], FreeDeleter> state_;
  const std::uint8_t* blocked_;  ///< grid.blocked()
  /// Bucket k holds cells whose tentative distance is in [k, k+1) cells. Edges are 1 or √2 cells, so a cell
  /// settled from bucket k lands in k+1 or k+2: three buckets in a ring, reused, are all that is ever live.
  /// Each bucket is bucket_sizes_[b] cells of bucket_cells_[b], whose size() is only its capacity: cells are
  /// appended through a raw pointer with the count in a local (std::vector::push_back reloads its bounds
  /// after every byte store, which V8 does not optimise away — the loop ran 2× slower in WebAssembly).
  std::array<std::vector<int>, 3> bucket_cells_;
  std::array<std::size_t, 3> bucket_sizes_{};
  std::size_t current_bucket_ = 0;
};

/// A node's two heuristic values [cost].
struct Estimate {
  double order = 0.0;  ///< what the search orders by (before the heuristic weight)
  double bound = 0.0;  ///< never more than the cost of any path from the node to the goal
};

class Heuristic {
 public:
  /// The distances to the goal a plan's searches share (each settles lazily, once): octile for the order,
  /// Chebyshev for the bound.
  struct Distances {
    ObstacleDistance& octile;
    ObstacleDistance& chebyshev;
  };

  /// `modes` are the modes the search may use (the single-mode search uses fewer than the configuration).
  /// Orders by `config.heuristic`.
  Heuristic(const World& world, const PlannerConfig& config, const std::vector<Mode>& modes,
            const ModalConnector& curves, Distances distances, const Goal& goal);

  /// `at_start`: the node is the start, where a switch costs less.
  Estimate operator()(const Pose& pose, Mode mode, bool at_start) {
    const double b = bound(pose, mode, at_start);
    return {order(pose, mode, at_start, b), b};
  }

  /// The admissible bound: never more than the cost of any path from the node to the goal (its driving time, when
  /// the search is in seconds: searches_in_seconds).
  double bound(const Pose& pose, Mode mode, bool at_start);
  /// The same bound on the driving time [s], under the time objective (+inf under the cost's: nothing to bound).
  double time_bound(const Pose& pose, Mode mode, bool at_start);
  /// What the search orders by, given the node's bound (the bound itself for "admissible"). Separate from
  /// bound() so that a node the bound prunes never pays for it. The paper's and the cost order are in metres of
  /// cost under either objective: under the time objective the search runs as the cost objective's.
  double order(const Pose& pose, Mode mode, bool at_start, double bound);

 private:
  /// What a bound charges: metres of cost, or seconds.
  struct Prices {
    double per_metre = 1.0;        ///< of travel
    double steer_per_rad = 0.0;    ///< of heading turned in a steered mode, besides the travel (+inf: none enabled)
    double spin_per_rad = 0.0;     ///< of heading spun (+inf: spin not enabled)
    double switch_here = 0.0;      ///< a switch
    double switch_at_start = 0.0;  ///< a switch at the start node
  };
  double lower_bound(const Prices& prices, const Pose& pose, Mode mode, bool at_start, double chebyshev_distance) const;
  double paper(const Pose& pose, Mode mode, bool at_start, double obstacle_distance) const;
  /// The curve term of mode `mode` to the goal: its shortest curve's length (paper) or cheapest curve's cost.
  double curve_estimate(Mode mode, const Pose& pose, const std::array<Pose, 3>& targets, int target_count) const;
  bool enabled(Mode m) const { return enabled_[static_cast<int>(m)]; }
  /// The mode's shortest curve to an exact goal pose (ModalConnector::length), remembered for the last pose.
  double length_to_goal(Mode mode, const Pose& pose) const;

  struct CurveLength {
    Pose pose{std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0};  ///< NaN: nothing remembered yet
    Mode mode = Mode::ackermann;
    double length = 0.0;
  };
  mutable CurveLength last_curve_;

  HeuristicKind kind_;
  const std::vector<Mode>& modes_;
  const ModalConnector& curves_;
  Goal goal_;
  std::array<bool, kModeCount> enabled_{};
  bool can_translate_ = false;  ///< some enabled mode moves the centre
  double steered_radius_;       ///< the smallest turning radius of the enabled steered modes [m] (+inf: none)
  /// The search's (bound()). Cost: steer_per_rad the least C_steer cost per radian of heading change in a steered
  /// mode, spin_per_rad the wheels' arc per radian of spinning. Seconds when the search is in seconds.
  Prices prices_;
  /// Seconds (time_bound(); the constructor says why), under the time objective.
  std::optional<Prices> time_prices_;
  /// The goal is a pose, not a region: the Reeds–Shepp length to it bounds a path that stays in a steered mode.
  /// (To a region it would not: a path may end beside the goal's centre, where Reeds–Shepp needs a manoeuvre.)
  bool exact_goal_ = false;
  /// How much less than the Reeds–Shepp length to the goal a path may be that ends within kGoalPositionSlack
  /// and kGoalHeadingSlack of it: the Reeds–Shepp distance between two poses 1e-6 m and 1e-6 rad apart is at
  /// most 4·√(R·1e-6) + R·1e-6 (a sideways shift by a parallel-parking manoeuvre), under 1 cm for R ≤ 6 m; the
  /// triangle inequality of the Reeds–Shepp metric does the rest.
  static constexpr double kReedsSheppSlack = 0.01;
  Distances distances_;
};

}  // namespace quadsteer
