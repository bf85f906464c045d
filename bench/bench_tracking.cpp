// Closed-loop tracking (tracking/tracker.hpp; budget: a 20 s trajectory in ≤ 5 ms natively, issue 27): each paper
// scenario is planned once, then track() drives its trajectory at 100 Hz with the default disturbances, seed 1. The
// counter "planned_s" is the trajectory's execution time: time × 20 / planned_s is the time of a 20 s trajectory.
//   build/native/bench_tracking --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include "quadsteer/io/scenario_json.hpp"
#include "quadsteer/plan/planner.hpp"
#include "quadsteer/tracking/tracker.hpp"

namespace quadsteer {
namespace {

struct Planned {
  Scenario scenario;
  std::unique_ptr<World> world;
  PlanResult result;
};

const Planned& planned(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Planned>> cache;
  auto& p = cache[name];
  if (!p) {
    p = std::make_unique<Planned>();
    p->scenario = io::load_scenario_file(std::string(QUADSTEER_SOURCE_DIR) + "/scenarios/" + name + ".json").scenario;
    p->world = std::make_unique<World>(p->scenario.map, p->scenario.robot);
    p->result = plan_scenario(p->scenario);
  }
  return *p;
}

void BM_Track(benchmark::State& state, const std::string& name) {
  const Planned& p = planned(name);
  if (!p.result.trajectory) {
    state.SkipWithError("the scenario did not plan");
    return;
  }
  const tracking::TrackingOptions options;
  double planned_time = 0.0;
  for (auto _ : state) {
    const tracking::TrackingResult r = tracking::track(*p.result.trajectory, *p.world, options);
    planned_time = r.metrics.planned_time;
    benchmark::DoNotOptimize(r.metrics.overall.mean_lateral);
  }
  state.counters["planned_s"] = planned_time;
}

}  // namespace

BENCHMARK_CAPTURE(BM_Track, env1_s1, std::string("env1-s1"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Track, env1_s2, std::string("env1-s2"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Track, env1_s3, std::string("env1-s3"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Track, env2_s1, std::string("env2-s1"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Track, env2_s2, std::string("env2-s2"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Track, env2_s3, std::string("env2-s3"))->Unit(benchmark::kMillisecond);

}  // namespace quadsteer
