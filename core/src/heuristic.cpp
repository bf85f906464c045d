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
  blocked_.assign(static_cast<std::size_t>(cols_) * rows_, 0);
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < cols_; ++c) {
      const Vec2 centre = origin_ + Vec2((c + 0.5) * cell_, (r + 0.5) * cell_);
      blocked_[static_cast<std::size_t>(r) * cols_ + c] = clearance_upper_bound(world, centre) <= keep_out;
    }
}

int CentreGrid::index_of(const Vec2& p) const {
  const double fc = std::floor((p.x() - origin_.x()) / cell_), fr = std::floor((p.y() - origin_.y()) / cell_);
  if (!(fc >= 0 && fr >= 0 && fc < cols_ && fr < rows_)) return -1;
  return static_cast<int>(fr) * cols_ + static_cast<int>(fc);
}

ObstacleDistance::ObstacleDistance(const CentreGrid& grid, const Vec2& goal) : grid_(grid) {
  const std::size_t n = static_cast<std::size_t>(grid.cols()) * grid.rows();
  distance_.assign(n, kInf);
  settled_.assign(n, 0);
  const int g = grid.index_of(goal);
  if (g >= 0) {
    distance_[g] = 0.0;
    buckets_[0].push_back(g);
  }
}

double ObstacleDistance::operator()(const Vec2& p) {
  const int i = grid_.index_of(p);
  if (i < 0) return kInf;
  if (!settled_[i]) settle_until(i);
  return distance_[i] * grid_.cell_size();  // kept in cells while settling
}

void ObstacleDistance::settle_until(int target) {
  static constexpr int kDc[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDr[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  static constexpr double kStep[8] = {1, 1, 1, 1, kSqrt2, kSqrt2, kSqrt2, kSqrt2};
  const int cols = grid_.cols(), rows = grid_.rows();
  auto live = [this] { return !buckets_[0].empty() || !buckets_[1].empty() || !buckets_[2].empty(); };
  while (!settled_[target] && live()) {
    std::vector<int>& bucket = buckets_[current_bucket_ % 3];
    for (std::size_t j = 0; j < bucket.size(); ++j) {  // pushes go to the other two buckets, never this one
      const int i = bucket[j];
      if (settled_[i]) continue;
      settled_[i] = 1;
      const int c = i % cols, r = i / cols;
      const double d = distance_[i];
      for (int k = 0; k < 8; ++k) {
        const int nc = c + kDc[k], nr = r + kDr[k];
        if (nc < 0 || nr < 0 || nc >= cols || nr >= rows) continue;
        const int n = nr * cols + nc;
        if (grid_.blocked(n) || settled_[n]) continue;
        const double nd = d + kStep[k];
        if (nd < distance_[n]) {
          distance_[n] = nd;
          // d ∈ [k, k+1) and a step of 1 or √2 give k+1 or k+2; the clamp guards rounding at the boundaries.
          const std::size_t b = std::min(std::max(static_cast<std::size_t>(nd), current_bucket_ + 1), current_bucket_ + 2);
          buckets_[b % 3].push_back(n);
        }
      }
    }
    bucket.clear();
    ++current_bucket_;
  }
  settled_[target] = 1;  // if the buckets ran out first, the target is unreachable and stays +inf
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
