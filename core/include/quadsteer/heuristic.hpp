// The search heuristic (paper, "Cost and Heuristic Functions"):
//   paper       h = max(h_2D, min_m' [h_curve(m') + C_switch·[m ≠ m']] + C_switch·[goal mode set, m' ≠ it])
//   admissible  h = max(h_2D/√2 − r_xy, |Δp|, |Δθ|/κ_turn) + C_switch·[goal mode set, m ≠ it]
// h_2D is a Dijkstra from the goal over a grid of xy_resolution cells, computed lazily (it settles cells
// only as far as queries reach). Why the admissible terms never overestimate: docs/planner.md.
#pragma once

#include <cstdint>
#include <optional>
#include <queue>
#include <vector>

#include "quadsteer/curves/modal_curve.hpp"
#include "quadsteer/planner_config.hpp"
#include "quadsteer/world.hpp"

namespace quadsteer {

/// Obstacle-aware distance to the goal ignoring kinematics: an 8-connected Dijkstra from the goal cell
/// over cells that could hold the robot's centre (a cell is blocked only when no valid centre can lie in
/// it: its clearance is below the inscribed radius minus the discretization slack).
class ObstacleDistance {
 public:
  ObstacleDistance(const World& world, double cell_size, const Vec2& goal);

  /// Grid distance [m] from the cell holding `p` to the goal cell; +inf when unreachable.
  double operator()(const Vec2& p);
  double cell_size() const { return cell_; }

 private:
  int index_of(const Vec2& p) const;
  void settle_until(int index);

  double cell_;
  Vec2 origin_;
  int cols_ = 0, rows_ = 0;
  std::vector<std::uint8_t> blocked_;
  std::vector<double> distance_;
  std::vector<std::uint8_t> settled_;
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> frontier_;
};

class Heuristic {
 public:
  Heuristic(const World& world, const PlannerConfig& config, const ModalConnector& curves, const Pose& goal,
            std::optional<Mode> goal_mode);

  double operator()(const Pose& pose, Mode mode);

 private:
  double paper(const Pose& pose, Mode mode, double obstacle_distance) const;
  double admissible(const Pose& pose, Mode mode, double obstacle_distance) const;

  const PlannerConfig& config_;
  const ModalConnector& curves_;
  Pose goal_;
  std::optional<Mode> goal_mode_;
  double switch_cost_;
  double min_turn_radius_;  ///< the least arc length per radian of heading change over the enabled modes
  ObstacleDistance obstacle_distance_;
};

}  // namespace quadsteer
