// Reeds–Shepp query cost on a fixed set of random pose pairs: positions uniform in a 20 m square, headings
// uniform, turning radius 0.589 m. The time column is ns per query; "per_query" repeats it as a counter.
// Run: build/rs/bench_reeds_shepp --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <array>
#include <random>
#include <utility>
#include <vector>

#include "quadsteer/curves/reeds_shepp.hpp"

namespace {

using quadsteer::Pose;
using quadsteer::kPi;
namespace rs = quadsteer::rs;

constexpr std::size_t kPairCount = 4096;  // a power of two, so the index wraps with a mask
constexpr double kRadius = 0.589;

const std::vector<std::pair<Pose, Pose>>& pose_pairs() {
  static const std::vector<std::pair<Pose, Pose>> pairs = [] {
    std::mt19937_64 rng(20240601);
    std::uniform_real_distribution<double> position(0.0, 20.0), heading(-kPi, kPi);
    std::vector<std::pair<Pose, Pose>> out(kPairCount);
    for (auto& [from, to] : out) {
      from = {position(rng), position(rng), heading(rng)};
      to = {position(rng), position(rng), heading(rng)};
    }
    return out;
  }();
  return pairs;
}

void report_per_query(benchmark::State& state) {
  state.SetItemsProcessed(state.iterations());
  state.counters["per_query"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                   benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_ReedsSheppDistance(benchmark::State& state) {
  const auto& pairs = pose_pairs();
  const rs::ReedsShepp solver(kRadius);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solver.distance(pairs[i].first, pairs[i].second));
    i = (i + 1) & (kPairCount - 1);
  }
  report_per_query(state);
}
BENCHMARK(BM_ReedsSheppDistance);

void BM_ReedsSheppShortest(benchmark::State& state) {
  const auto& pairs = pose_pairs();
  const rs::ReedsShepp solver(kRadius);
  std::size_t i = 0;
  for (auto _ : state) {
    rs::Path path = solver.shortest(pairs[i].first, pairs[i].second);
    benchmark::DoNotOptimize(path);
    i = (i + 1) & (kPairCount - 1);
  }
  report_per_query(state);
}
BENCHMARK(BM_ReedsSheppShortest);

/// The planner's Ackermann prices with Table I/II: 1 per straight metre, arcs at 30° add C_steer·φmax per 0.2 m,
/// reversing adds C_reverse per 0.2 m, 0.52 per unit of steer change and 1 per cusp.
rs::Pricing ackermann_pricing() {
  rs::Pricing p;
  const double steer = (kPi / 6) / 0.2, reverse = 2.0 / 0.2;
  p.straight_forward = 1.0;
  p.straight_reverse = 1.0 + reverse;
  p.arc_forward = 1.0 + steer;
  p.arc_reverse = 1.0 + reverse + steer;
  p.steer_change = kPi / 6;
  p.direction_change = 1.0;
  return p;
}

// What the "cost" heuristic asks per node and mode: the price of the cheapest word.
void BM_ReedsSheppCheapestCost(benchmark::State& state) {
  const auto& pairs = pose_pairs();
  const rs::ReedsShepp solver(kRadius);
  const rs::Pricing pricing = ackermann_pricing();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solver.cheapest_cost(pairs[i].first, pairs[i].second, pricing));
    i = (i + 1) & (kPairCount - 1);
  }
  report_per_query(state);
}
BENCHMARK(BM_ReedsSheppCheapestCost);

// What a terminal connection asks per mode and target: the three cheapest words, built.
void BM_ReedsSheppThreeCheapest(benchmark::State& state) {
  const auto& pairs = pose_pairs();
  const rs::ReedsShepp solver(kRadius);
  const rs::Pricing pricing = ackermann_pricing();
  std::array<rs::PricedPath, rs::kMaxCheapest> out;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solver.cheapest(pairs[i].first, pairs[i].second, pricing, out.data(), 3));
    i = (i + 1) & (kPairCount - 1);
  }
  report_per_query(state);
}
BENCHMARK(BM_ReedsSheppThreeCheapest);

// The teaching path: every image solved directly and every word's path built; for comparison only.
void BM_ReedsSheppAllCandidates(benchmark::State& state) {
  const auto& pairs = pose_pairs();
  const rs::ReedsShepp solver(kRadius);
  std::size_t i = 0;
  for (auto _ : state) {
    std::vector<rs::Path> paths = solver.all_candidates(pairs[i].first, pairs[i].second);
    benchmark::DoNotOptimize(paths.data());
    i = (i + 1) & (kPairCount - 1);
  }
  report_per_query(state);
}
BENCHMARK(BM_ReedsSheppAllCandidates);

}  // namespace
