#include "quadsteer/search/heuristic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>

namespace quadsteer {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSqrt2 = 1.41421356237309504880;

/// An upper bound on the distance from p to the nearest occupied cell or the map border: the distance to
/// the nearest occupied cell centre is at most the field's value at p's cell plus p's offset from that
/// cell's centre.
double clearance_upper_bound(const World& world, const Vec2& p) {
  const GridMap& map = world.map();
  const CellIndex cell = map.cell_of(p.x(), p.y());
  return world.footprint().distance_field().distance_at(cell.col, cell.row) +
         (p - map.cell_center(cell.col, cell.row)).norm();
}

}  // namespace

CentreGrid::CentreGrid(const World& world, double cell_size, const Deadline& deadline)
    : cell_(cell_size), origin_(world.map().origin()) {
  const GridMap& map = world.map();
  cols_ = saturating_int(std::ceil(map.width() / cell_ - 1e-9), 1);
  rows_ = saturating_int(std::ceil(map.height() / cell_ - 1e-9), 1);
  // A valid centre p has clearance > r_in, and p lies within the half-diagonal of its cell's centre.
  const double keep_out = world.robot().inscribed_radius() - cell_ * kSqrt2 / 2;
  assign_within(blocked_, static_cast<std::size_t>(stride()) * (rows_ + 2), std::uint8_t{1}, deadline,
                "building the heuristic's grid");
  for (int r = 0; r < rows_; ++r) {
    deadline.enforce("building the heuristic's grid");
    for (int c = 0; c < cols_; ++c) {
      const Vec2 centre = origin_ + Vec2((c + 0.5) * cell_, (r + 0.5) * cell_);
      blocked_[static_cast<std::size_t>(r + 1) * stride() + c + 1] = clearance_upper_bound(world, centre) <= keep_out;
    }
  }
}

int CentreGrid::index_of(const Vec2& p) const {
  const double fc = std::floor((p.x() - origin_.x()) / cell_), fr = std::floor((p.y() - origin_.y()) / cell_);
  if (!(fc >= 0 && fr >= 0 && fc < cols_ && fr < rows_)) return -1;
  return (static_cast<int>(fr) + 1) * stride() + static_cast<int>(fc) + 1;
}

ObstacleDistance::ObstacleDistance(const CentreGrid& grid, const Vec2& goal, double radius, GridMetric metric,
                                   const Deadline& deadline)
    : grid_(grid),
      deadline_(deadline),
      neighbour_offsets_{1, -1, grid.stride(), -grid.stride(), grid.stride() + 1, -grid.stride() + 1,
                         grid.stride() - 1, -grid.stride() - 1},
      step_lengths_{1, 1, 1, 1, 0, 0, 0, 0},
      distance_(new double[grid.blocked().size()]),
      state_(static_cast<std::uint8_t*>(std::calloc(grid.blocked().size(), 1))),
      blocked_(grid.blocked().data()) {
  if (!state_) throw std::bad_alloc();
  deadline.enforce("setting up the heuristic's distance to the goal");
  const double diagonal = metric == GridMetric::octile ? kSqrt2 : 1.0;
  for (int k = 4; k < 8; ++k) step_lengths_[k] = diagonal;
  const int g = grid.index_of(goal);
  if (g >= 0) add_source(g);  // even when blocked: the search never asks about a blocked cell itself
  if (!(radius > 0)) return;
  // The cells whose centres lie within `radius` + half a diagonal: any point within `radius` of the goal is in one.
  const double cell = grid.cell_size(), reach = radius + cell * kSqrt2 / 2;
  const Vec2 origin = grid.origin();
  const int c0 = saturating_int(std::floor((goal.x() - reach - origin.x()) / cell), 0);
  const int c1 = saturating_int(std::floor((goal.x() + reach - origin.x()) / cell), -1, grid.cols() - 1);
  const int r0 = saturating_int(std::floor((goal.y() - reach - origin.y()) / cell), 0);
  const int r1 = saturating_int(std::floor((goal.y() + reach - origin.y()) / cell), -1, grid.rows() - 1);
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c) {
      const Vec2 centre = origin + Vec2((c + 0.5) * cell, (r + 0.5) * cell);
      const int i = (r + 1) * grid.stride() + c + 1;
      if ((centre - goal).norm() <= reach && !blocked_[i] && state_[i] == kOpen) add_source(i);
    }
}

void ObstacleDistance::add_source(int index) {
  distance_[index] = 0.0;
  state_[index] = kReached;
  bucket_cells_[0].push_back(index);
  bucket_sizes_[0] = bucket_cells_[0].size();
}

double ObstacleDistance::operator()(const Vec2& p) {
  const int i = grid_.index_of(p);
  if (i < 0 || blocked_[i]) return kInf;  // the search never enters a blocked cell
  if (state_[i] != kSettled) settle_until(i);
  return distance_[i] * grid_.cell_size();  // kept in cells while settling
}

namespace {

/// Room for `count` cells in a bucket's storage, growing it geometrically.
int* room_for(std::vector<int>& cells, std::size_t count) {
  if (cells.size() < count) cells.resize(std::max(count, 2 * cells.size()));
  return cells.data();
}

}  // namespace

void ObstacleDistance::settle_until(int target) {
  // Locals, not members: the byte stores into `state` may alias anything, so the compiler would otherwise
  // reload members after each of them (V8 does not recover from that as a native CPU's store forwarding does).
  std::uint8_t* const state = state_.get();
  const std::uint8_t* const blocked = blocked_;
  double* const distance = distance_.get();
  const std::array<int, 8> offsets = neighbour_offsets_;
  const std::array<double, 8> steps = step_lengths_;
  while (state[target] != kSettled && (bucket_sizes_[0] | bucket_sizes_[1] | bucket_sizes_[2]) != 0) {
    deadline_.enforce("the heuristic's distance to the goal");
    const std::size_t now = current_bucket_ % 3, near = (current_bucket_ + 1) % 3, far = (current_bucket_ + 2) % 3;
    // d ∈ [k, k+1) and a step of 1 or √2 (or 1) give k+1 or k+2 (rounding at the boundaries included): the bucket
    // of a tentative distance nd is k+2 exactly when nd ≥ k+2.
    const double far_from = static_cast<double>(current_bucket_ + 2);
    const int* const cells = bucket_cells_[now].data();
    const std::size_t now_size = bucket_sizes_[now];
    std::size_t near_size = bucket_sizes_[near], far_size = bucket_sizes_[far];
    for (std::size_t j = 0; j < now_size; ++j) {  // pushes go to the other two buckets, never this one
      const int i = cells[j];
      if (state[i] == kSettled) continue;
      state[i] = kSettled;
      const double d = distance[i];
      int* const near_cells = room_for(bucket_cells_[near], near_size + 8);
      int* const far_cells = room_for(bucket_cells_[far], far_size + 8);
      for (int k = 0; k < 8; ++k) {
        const int n = i + offsets[k];
        if (blocked[n]) continue;  // including the ring around the grid
        const std::uint8_t seen = state[n];
        if (seen == kSettled) continue;
        const double nd = d + steps[k];
        if (seen == kOpen || nd < distance[n]) {
          distance[n] = nd;
          state[n] = kReached;
          if (nd < far_from) near_cells[near_size++] = n;
          else far_cells[far_size++] = n;
        }
      }
    }
    bucket_sizes_[now] = 0;
    bucket_sizes_[near] = near_size;
    bucket_sizes_[far] = far_size;
    ++current_bucket_;
  }
  if (state[target] == kOpen) distance[target] = kInf;  // the buckets ran out first: unreachable
  state[target] = kSettled;
}

Heuristic::Heuristic(const World& world, const PlannerConfig& config, const std::vector<Mode>& modes,
                     const ModalConnector& curves, Distances distances, const Goal& goal)
    : kind_(config.heuristic),
      modes_(modes),
      curves_(curves),
      goal_(goal),
      distances_(distances) {
  const Robot& robot = world.robot();
  for (Mode m : modes) enabled_[static_cast<int>(m)] = true;
  can_translate_ = enabled(Mode::ackermann) || enabled(Mode::lateral) || enabled(Mode::parallel);
  steered_radius_ = kInf;
  for (Mode m : {Mode::ackermann, Mode::lateral})
    if (enabled(m)) steered_radius_ = std::min(steered_radius_, 1.0 / robot.max_curvature(m));
  // Turning by α at a steer angle φ takes α/κ(φ) metres and charges C_steer·|φ| per Δs of them: per radian,
  // C_steer·|φ|/(κ(φ)·Δs) with κ = 2·tan|φ|/wheelbase. |φ|/tan|φ| falls as |φ| grows, so full lock is the
  // cheapest way to turn: C_steer·φmax·R/Δs per radian, least for the smallest radius R.
  prices_.steer_per_rad = std::isfinite(steered_radius_) ? config.weights.steer * robot.params().max_steer *
                                                                     steered_radius_ / robot.step_length()
                                                               : kInf;
  prices_.spin_per_rad = enabled(Mode::spin) ? robot.wheel_circle_radius() : kInf;
  prices_.switch_here = robot.switch_cost(false);
  prices_.switch_at_start = robot.switch_cost(true);
  if (config.objective == Objective::time) {
    // Seconds: every metre takes at least 1/v_max (a run's time grows by at least that per metre, braking included,
    // docs/planner.md), a spin's wheels roll at v_max at most, steering takes no time of its own (the turn's length
    // is counted), a switch t_switch.
    const double v_max = drive_limits(robot, config.drive_speed).v_max;
    Prices seconds;
    seconds.per_metre = 1.0 / v_max;
    seconds.steer_per_rad = std::isfinite(steered_radius_) ? 0.0 : kInf;
    seconds.spin_per_rad = enabled(Mode::spin) ? robot.wheel_circle_radius() / v_max : kInf;
    seconds.switch_here = seconds.switch_at_start = robot.params().t_switch;
    time_prices_ = seconds;
    if (searches_in_seconds(config)) prices_ = seconds;
  }
  exact_goal_ = goal.tolerance.xy == 0.0 && goal.tolerance.heading == 0.0 && !goal.tolerance.any_heading;
}

double Heuristic::bound(const Pose& pose, Mode mode, bool at_start) {
  return lower_bound(prices_, pose, mode, at_start, distances_.chebyshev(pose.position()));
}

double Heuristic::time_bound(const Pose& pose, Mode mode, bool at_start) {
  if (!time_prices_) return kInf;
  return lower_bound(*time_prices_, pose, mode, at_start, distances_.chebyshev(pose.position()));
}


double Heuristic::order(const Pose& pose, Mode mode, bool at_start, double bound) {
  if (kind_ == HeuristicKind::admissible || !std::isfinite(bound)) return bound;
  // The order is the cost's under either objective: it guides the search, the bound prunes it (docs/planner.md,
  // "Planning for time").
  return paper(pose, mode, at_start, distances_.octile(pose.position()));
}

double Heuristic::curve_estimate(Mode mode, const Pose& pose, const std::array<Pose, 3>& targets,
                                 int target_count) const {
  const double tolerance = goal_.tolerance.heading;
  double best = kInf;
  for (int i = 0; i < target_count; ++i)
    best = std::min(best, kind_ == HeuristicKind::cost ? curves_.cheapest_cost(mode, pose, targets[i], tolerance)
                          : exact_goal_                 ? length_to_goal(mode, pose)
                                                        : curves_.length(mode, pose, targets[i], tolerance));
  return std::max(0.0, best - goal_.tolerance.xy);  // the curves aim at the centre of a goal region
}

double Heuristic::length_to_goal(Mode mode, const Pose& pose) const {
  // The bound and the order of a node both ask for its mode's curve: the second time is a lookup.
  if (!(last_curve_.mode == mode && last_curve_.pose.x == pose.x && last_curve_.pose.y == pose.y &&
        last_curve_.pose.theta == pose.theta))
    last_curve_ = {pose, mode, curves_.length(mode, pose, goal_.pose)};
  return last_curve_.length;
}

double Heuristic::paper(const Pose& pose, Mode mode, bool at_start, double obstacle_distance) const {
  // max(h_2D, min_m' X_m'): as soon as one X_m' ≤ h_2D the result is h_2D, so the current mode (no switch
  // cost, the likeliest to be small) goes first and the remaining curves are skipped.
  const CostModel& cost = curves_.cost_model();
  const double switch_here = cost.switch_cost(at_start), switch_later = cost.switch_cost(false);
  std::array<Pose, 3> targets;
  const int target_count = goal_targets(goal_, pose, targets);
  double best_curve = kInf;
  auto settles_it = [&](Mode m) {
    double x = m == mode ? 0.0 : switch_here;
    if (goal_.mode && m != *goal_.mode) x += switch_later;
    if (x >= best_curve) return false;
    best_curve = std::min(best_curve, x + curve_estimate(m, pose, targets, target_count));
    return best_curve <= obstacle_distance;
  };
  if (enabled(mode) && settles_it(mode)) return obstacle_distance;
  for (Mode m : modes_)
    if (m != mode && settles_it(m)) return obstacle_distance;
  return std::max(obstacle_distance, best_curve);
}

double Heuristic::lower_bound(const Prices& prices, const Pose& pose, Mode mode, bool at_start,
                              double chebyshev_distance) const {
  if (!std::isfinite(chebyshev_distance)) return kInf;
  // Distance still to cover: straight, and around obstacles (the Chebyshev grid distance ≤ length + cell,
  // docs/planner.md).
  const double grid = std::max(0.0, chebyshev_distance - distances_.chebyshev.cell_size());
  const double distance = std::max(grid, goal_.position_residual(pose));
  const double turn = goal_.heading_residual(pose.theta);
  const bool must_move = distance > kGoalPositionSlack, must_turn = turn > kGoalHeadingSlack;
  if (must_move && !can_translate_) return kInf;

  const double per_metre = prices.per_metre, steer_per_rad = prices.steer_per_rad, spin_per_rad = prices.spin_per_rad;
  double motion = per_metre * distance;
  if (must_turn) {
    // Turning α_s of the heading change in spin and the rest steered costs at least
    // max(distance, R·(turn − α_s)) + C_steer-rate·(turn − α_s) + spin-rate·α_s; the minimum over α_s of this
    // piecewise-linear function lies at α_s = 0, α_s = turn, or where R·(turn − α_s) = distance.
    auto split = [&](double spun) {
      const double steered = turn - spun;
      const double steer_part = steered > 0 ? per_metre * std::max(distance, steered_radius_ * steered) +
                                                  steer_per_rad * steered
                                            : per_metre * distance;
      return steer_part + (spun > 0 ? spin_per_rad * spun : 0.0);
    };
    motion = kInf;
    if (std::isfinite(steered_radius_)) motion = split(0.0);
    if (std::isfinite(spin_per_rad)) {
      motion = std::min(motion, split(turn));
      if (std::isfinite(steered_radius_) && distance < steered_radius_ * turn)
        motion = std::min(motion, split(turn - distance / steered_radius_));
    }
    if (!std::isfinite(motion)) return kInf;  // no enabled mode can turn
  }
  // A switch that must still happen: parallel cannot turn, spin cannot move, the goal may ask for another mode.
  const bool must_switch = (goal_.mode && mode != *goal_.mode) || (mode == Mode::parallel && must_turn) ||
                           (mode == Mode::spin && must_move);
  const double switch_here = at_start ? prices.switch_at_start : prices.switch_here;
  const double any_path = motion + (must_switch ? switch_here : 0.0);
  if (!exact_goal_ || !(mode == Mode::ackermann || mode == Mode::lateral) || (goal_.mode && mode != *goal_.mode))
    return any_path;
  // A path that stays in a steered mode is no shorter than the mode's Reeds–Shepp curve (the shortest path of
  // bounded curvature, forwards and backwards); one that leaves it pays a switch on top of the bound above.
  const double curve = length_to_goal(mode, pose) - kReedsSheppSlack;
  const double staying = per_metre * std::max(distance, curve) + (must_turn ? steer_per_rad * turn : 0.0);
  const double leaving = modes_.size() > 1 ? motion + switch_here : kInf;
  return std::max(any_path, std::min(staying, leaving));
}

}  // namespace quadsteer
