// Collision-checking throughput on a paper-sized map (20 m × 20 m at 0.05 m): a 9 × 9 maze with 2 m
// corridors and 0.2 m walls, robot 1.00 m × 0.62 m (paper Table I), uniformly random poses.
//   build/grid/bench_collision --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "quadsteer/world/collision.hpp"
#include "quadsteer/world/distance_field.hpp"
#include "quadsteer/world/grid_map.hpp"

namespace quadsteer {
namespace {

constexpr double kRobotLength = 1.00;
constexpr double kRobotWidth = 0.62;

/// A perfect maze carved by depth-first search: n × n rooms of `pitch`, walls of `wall` thickness.
MapSpec maze(int n, double pitch, double wall, unsigned seed) {
  std::mt19937 rng(seed);
  // east[i][j]: wall between room (i, j) and (i+1, j); north[i][j]: between (i, j) and (i, j+1).
  std::vector<std::vector<bool>> east(n, std::vector<bool>(n, true)), north = east,
                                                                      seen(n, std::vector<bool>(n, false));
  std::vector<std::pair<int, int>> stack{{0, 0}};
  seen[0][0] = true;
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    std::vector<std::pair<int, int>> next;
    for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int a = i + di, b = j + dj;
      if (a >= 0 && b >= 0 && a < n && b < n && !seen[a][b]) next.push_back({a, b});
    }
    if (next.empty()) {
      stack.pop_back();
      continue;
    }
    const auto [a, b] = next[rng() % next.size()];
    if (a != i) east[std::min(a, i)][j] = false;
    if (b != j) north[i][std::min(b, j)] = false;
    seen[a][b] = true;
    stack.push_back({a, b});
  }
  MapSpec spec;
  spec.width = spec.height = n * pitch + wall;
  spec.resolution = 0.05;
  const double side = spec.width;
  spec.obstacles = {RectObstacle{0, 0, side, wall}, RectObstacle{0, side - wall, side, wall},
                    RectObstacle{0, 0, wall, side}, RectObstacle{side - wall, 0, wall, side}};
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (i + 1 < n && east[i][j])
        spec.obstacles.push_back(RectObstacle{(i + 1) * pitch, j * pitch, wall, pitch + wall});
      if (j + 1 < n && north[i][j])
        spec.obstacles.push_back(RectObstacle{i * pitch, (j + 1) * pitch, pitch + wall, wall});
    }
  }
  return spec;
}

const MapSpec& paper_maze() {
  static const MapSpec spec = maze(9, 2.2, 0.2, 42);  // 9·2.2 + 0.2 = 20 m
  return spec;
}

/// 50 obstacles on 20 m × 20 m: 20 rectangles, 15 circles, 15 non-convex stars.
MapSpec mixed_world(double side, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, side), size(0.2, 2.0), angle(0.0, kTwoPi);
  MapSpec spec;
  spec.width = spec.height = side;
  spec.resolution = 0.05;
  for (int i = 0; i < count; ++i) {
    const int kind = i % 10;
    if (kind < 4) {
      spec.obstacles.push_back(RectObstacle{u(rng), u(rng), size(rng), size(rng)});
    } else if (kind < 7) {
      spec.obstacles.push_back(CircleObstacle{u(rng), u(rng), 0.5 * size(rng)});
    } else {
      PolygonObstacle star;
      const Vec2 c{u(rng), u(rng)};
      const double r = size(rng), phase = angle(rng);
      for (int k = 0; k < 10; ++k) {
        const double a = phase + kTwoPi * k / 10;
        star.points.push_back(c + (k % 2 ? 0.4 * r : r) * Vec2{std::cos(a), std::sin(a)});
      }
      spec.obstacles.push_back(star);
    }
  }
  return spec;
}

std::vector<Pose> random_poses(const GridMap& map, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, map.width()), uy(0.0, map.height()), a(-kPi, kPi);
  std::vector<Pose> poses(count);
  for (Pose& p : poses) p = {map.origin().x() + ux(rng), map.origin().y() + uy(rng), a(rng)};
  return poses;
}

/// Poses whose centre is within the circumscribed radius of a wall: the ones that reach the exact test.
std::vector<Pose> near_wall(const FootprintChecker& checker, const std::vector<Pose>& poses) {
  std::vector<Pose> out;
  for (const Pose& p : poses) {
    if (checker.distance_field().clearance(p.x, p.y) <= checker.circumscribed_radius()) out.push_back(p);
  }
  return out;
}

void run_is_free(benchmark::State& state, const FootprintChecker& checker, const std::vector<Pose>& poses) {
  const std::size_t mask = poses.size() - 1;  // a power of two
  std::size_t i = 0, free_count = 0;
  for (auto _ : state) {
    free_count += checker.is_free(poses[i & mask]);
    ++i;
  }
  benchmark::DoNotOptimize(free_count);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["free_fraction"] = static_cast<double>(free_count) / static_cast<double>(i);
}

void BM_FootprintIsFree(benchmark::State& state) {
  static const GridMap map = GridMap::build(paper_maze());
  static const FootprintChecker checker(map, kRobotLength, kRobotWidth);
  static const std::vector<Pose> poses = random_poses(map, 1 << 16, 7);
  static const double near = static_cast<double>(near_wall(checker, poses).size()) / poses.size();
  run_is_free(state, checker, poses);
  state.counters["near_wall_fraction"] = near;
}
BENCHMARK(BM_FootprintIsFree);

void BM_FootprintIsFreeNearWalls(benchmark::State& state) {
  static const GridMap map = GridMap::build(paper_maze());
  static const FootprintChecker checker(map, kRobotLength, kRobotWidth);
  static const std::vector<Pose> poses = [] {
    const std::vector<Pose> near = near_wall(checker, random_poses(map, 1 << 18, 8));
    std::vector<Pose> out(std::size_t{1} << 15);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = near[i % near.size()];
    return out;
  }();
  run_is_free(state, checker, poses);
}
BENCHMARK(BM_FootprintIsFreeNearWalls);

void BM_FootprintIsFreeMixedWorld(benchmark::State& state) {
  static const GridMap map = GridMap::build(mixed_world(20.0, 50, 3));
  static const FootprintChecker checker(map, kRobotLength, kRobotWidth);
  static const std::vector<Pose> poses = random_poses(map, 1 << 16, 9);
  static const double near = static_cast<double>(near_wall(checker, poses).size()) / poses.size();
  run_is_free(state, checker, poses);
  state.counters["near_wall_fraction"] = near;
}
BENCHMARK(BM_FootprintIsFreeMixedWorld);

void BM_GridMapBuild(benchmark::State& state) {
  const MapSpec spec = mixed_world(20.0, 50, 3);
  for (auto _ : state) benchmark::DoNotOptimize(GridMap::build(spec));
}
BENCHMARK(BM_GridMapBuild)->Unit(benchmark::kMillisecond);

void BM_GridMapBuildMaze(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(GridMap::build(paper_maze()));
}
BENCHMARK(BM_GridMapBuildMaze)->Unit(benchmark::kMillisecond);

void BM_FootprintCheckerBuild(benchmark::State& state) {
  const GridMap map = GridMap::build(paper_maze());
  for (auto _ : state) benchmark::DoNotOptimize(FootprintChecker(map, kRobotLength, kRobotWidth));
}
BENCHMARK(BM_FootprintCheckerBuild)->Unit(benchmark::kMillisecond);

/// The largest size class: 200 m × 200 m at 0.05 m (4000 × 4000) with 500 obstacles.
void BM_GridMapBuild4000(benchmark::State& state) {
  const MapSpec spec = mixed_world(200.0, 500, 5);
  for (auto _ : state) benchmark::DoNotOptimize(GridMap::build(spec));
}
BENCHMARK(BM_GridMapBuild4000)->Unit(benchmark::kMillisecond);

void BM_FootprintCheckerBuild4000(benchmark::State& state) {
  const GridMap map = GridMap::build(mixed_world(200.0, 500, 5));
  for (auto _ : state) benchmark::DoNotOptimize(FootprintChecker(map, kRobotLength, kRobotWidth));
}
BENCHMARK(BM_FootprintCheckerBuild4000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace quadsteer
