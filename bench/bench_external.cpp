// Plans on imported public benchmark cases (docs/benchmarks.md), timed as a robot re-planning in a known map: the
// world and the planner are built once, plan() is timed. The MovingAI street query is a short plan on a 256 m map
// (2560² closed-set cells): what the per-plan heuristic tables cost when a search touches little of a large map.
//   build/native/bench_external --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include "quadsteer/io/benchmark_import.hpp"
#include "quadsteer/plan/planner.hpp"

namespace quadsteer {
namespace {

struct Imported {
  Scenario scenario;
  std::unique_ptr<World> world;
  std::unique_ptr<HybridAStar> planner;
  PlanRequest request;
};

const Imported& imported(io::BenchmarkSet set, const std::string& file, std::optional<int> index) {
  static std::map<std::string, std::unique_ptr<Imported>> cache;
  auto& p = cache[file + "#" + std::to_string(index.value_or(-1))];
  if (!p) {
    p = std::make_unique<Imported>();
    io::ImportOptions options;
    options.index = index;
    p->scenario =
        io::import_benchmark(set, std::string(QUADSTEER_SOURCE_DIR) + "/benchmarks/external/" + file, options).scenario;
    p->world = std::make_unique<World>(p->scenario.map, p->scenario.robot);
    p->planner = std::make_unique<HybridAStar>(*p->world, p->scenario.planner);
    p->request = plan_request(p->scenario);
  }
  return *p;
}

void BM_PlanImported(benchmark::State& state, io::BenchmarkSet set, const std::string& file, std::optional<int> index) {
  const Imported& p = imported(set, file, index);
  int expansions = 0;
  for (auto _ : state) {
    PlanResult r = p.planner->plan(p.request);
    if (!r.success) state.SkipWithError("no path");
    expansions = r.expansions;
    benchmark::DoNotOptimize(r);
  }
  state.counters["expansions"] = expansions;
}

BENCHMARK_CAPTURE(BM_PlanImported, movingai_Berlin_3, io::BenchmarkSet::movingai, "movingai/Berlin_0_256.map.scen", 3)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PlanImported, tpcap_Case4, io::BenchmarkSet::tpcap, "tpcap/Case4.csv", std::nullopt)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PlanImported, barn_world_0, io::BenchmarkSet::barn, "barn/world_0_cylinders.csv", std::nullopt)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace quadsteer
