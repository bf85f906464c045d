#include "quadsteer/heuristic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

CentreGrid::CentreGrid(const World& world, double cell_size) : cell_(cell_size), origin_(world.map().origin()) {
  const GridMap& map = world.map();
  cols_ = std::max(1, static_cast<int>(std::ceil(map.width() / cell_ - 1e-9)));
  rows_ = std::max(1, static_cast<int>(std::ceil(map.height() / cell_ - 1e-9)));
  // A valid centre p has clearance > r_in, and p lies within the half-diagonal of its cell's centre.
  const double keep_out = world.robot().inscribed_radius() - cell_ * kSqrt2 / 2;
  blocked_.assign(static_cast<std::size_t>(stride()) * (rows_ + 2), 1);
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < cols_; ++c) {
      const Vec2 centre = origin_ + Vec2((c + 0.5) * cell_, (r + 0.5) * cell_);
      blocked_[static_cast<std::size_t>(r + 1) * stride() + c + 1] = clearance_upper_bound(world, centre) <= keep_out;
    }
}

int CentreGrid::index_of(const Vec2& p) const {
  const double fc = std::floor((p.x() - origin_.x()) / cell_), fr = std::floor((p.y() - origin_.y()) / cell_);
  if (!(fc >= 0 && fr >= 0 && fc < cols_ && fr < rows_)) return -1;
  return (static_cast<int>(fr) + 1) * stride() + static_cast<int>(fc) + 1;
}

ObstacleDistance::ObstacleDistance(const CentreGrid& grid, const Vec2& goal)
    : grid_(grid),
      neighbour_offsets_{1, -1, grid.stride(), -grid.stride(), grid.stride() + 1, -grid.stride() + 1,
                         grid.stride() - 1, -grid.stride() - 1},
      distance_(grid.blocked().size(), kInf),
      state_(grid.blocked()) {
  const int g = grid.index_of(goal);
  if (g >= 0) {
    distance_[g] = 0.0;
    bucket_cells_[0].push_back(g);
    bucket_sizes_[0] = 1;
  }
}

double ObstacleDistance::operator()(const Vec2& p) {
  const int i = grid_.index_of(p);
  if (i < 0 || state_[i] == kBlocked) return kInf;  // the search never enters a blocked cell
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
  static constexpr double kStep[8] = {1, 1, 1, 1, kSqrt2, kSqrt2, kSqrt2, kSqrt2};
  // Locals, not members: the byte stores into `state` may alias anything, so the compiler would otherwise
  // reload members after each of them (V8 does not recover from that as a native CPU's store forwarding does).
  std::uint8_t* const state = state_.data();
  double* const distance = distance_.data();
  const std::array<int, 8> offsets = neighbour_offsets_;
  while (state[target] != kSettled && (bucket_sizes_[0] | bucket_sizes_[1] | bucket_sizes_[2]) != 0) {
    const std::size_t now = current_bucket_ % 3, near = (current_bucket_ + 1) % 3, far = (current_bucket_ + 2) % 3;
    // d ∈ [k, k+1) and a step of 1 or √2 give k+1 or k+2 (rounding at the boundaries included): the bucket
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
        if (state[n] != kOpen) continue;  // settled, blocked, or the ring around the grid
        const double nd = d + kStep[k];
        if (nd < distance[n]) {
          distance[n] = nd;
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
  state[target] = kSettled;  // if the buckets ran out first, the target is unreachable and stays +inf
}

Heuristic::Heuristic(const World& world, const PlannerConfig& config, const ModalConnector& curves,
                     const CentreGrid& centres, const Pose& goal, std::optional<Mode> goal_mode)
    : config_(config),
      curves_(curves),
      goal_(goal),
      goal_mode_(goal_mode),
      switch_cost_(world.robot().switch_cost(false)),
      obstacle_distance_(centres, goal.position()) {
  min_turn_radius_ = kInf;
  for (Mode m : config.modes) {
    if (m == Mode::parallel) continue;  // parallel never turns the heading
    const double per_radian =
        m == Mode::spin ? world.robot().wheel_circle_radius() : 1.0 / world.robot().max_curvature(m);
    min_turn_radius_ = std::min(min_turn_radius_, per_radian);
  }
}

double Heuristic::operator()(const Pose& pose, Mode mode) {
  const double d2 = obstacle_distance_(pose.position());
  return config_.heuristic == HeuristicKind::paper ? paper(pose, mode, d2) : admissible(pose, mode, d2);
}

double Heuristic::paper(const Pose& pose, Mode mode, double obstacle_distance) const {
  // max(h_2D, min_m' X_m'): as soon as one X_m' ≤ h_2D the result is h_2D, so the current mode (no switch
  // cost, the likeliest to be small) goes first and the remaining curves are skipped.
  double best_curve = kInf;
  auto settles_it = [&](Mode m) {
    double x = m == mode ? 0.0 : switch_cost_;
    if (goal_mode_ && m != *goal_mode_) x += switch_cost_;
    if (x >= best_curve) return false;
    best_curve = std::min(best_curve, x + curves_.length(m, pose, goal_));
    return best_curve <= obstacle_distance;
  };
  const bool mode_enabled = std::find(config_.modes.begin(), config_.modes.end(), mode) != config_.modes.end();
  if (mode_enabled && settles_it(mode)) return obstacle_distance;
  for (Mode m : config_.modes)
    if (m != mode && settles_it(m)) return obstacle_distance;
  return std::max(obstacle_distance, best_curve);
}

double Heuristic::admissible(const Pose& pose, Mode mode, double obstacle_distance) const {
  const double straight = std::hypot(goal_.x - pose.x, goal_.y - pose.y);
  const double turn = std::abs(angle_difference(goal_.theta, pose.theta));
  const double rotation = turn > 0 ? turn * min_turn_radius_ : 0.0;  // inf·0 guarded: parallel-only robots
  const double grid = std::max(0.0, obstacle_distance / kSqrt2 - obstacle_distance_.cell_size());
  double h = std::max({grid, straight, rotation});
  if (goal_mode_ && mode != *goal_mode_) h += switch_cost_;
  return h;
}

}  // namespace quadsteer
