// What runs after the search, next to the plan itself: the planner's own check of its path (plan/path_check.hpp, on by
// default) and the trajectory back-end (trajectory/trajectory.hpp: segmentation, smoothing, time profile, samples
// and metrics; budget: within 20 % of the planning time). Each of the paper's six scenarios is planned once, then
// check_path, make_trajectory and plan are timed on the same path.
//   build/native/bench_path_check --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include "quadsteer/io/scenario_json.hpp"
#include "quadsteer/plan/path_check.hpp"
#include "quadsteer/plan/planner.hpp"

namespace quadsteer {
namespace {

struct Planned {
  Scenario scenario;
  std::unique_ptr<World> world;
  std::unique_ptr<HybridAStar> planner;
  PlanRequest request;
  PlanResult result;
};

const Planned& planned(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Planned>> cache;
  auto& p = cache[name];
  if (!p) {
    p = std::make_unique<Planned>();
    p->scenario = io::load_scenario_file(std::string(QUADSTEER_SOURCE_DIR) + "/scenarios/" + name + ".json").scenario;
    p->world = std::make_unique<World>(p->scenario.map, p->scenario.robot);
    p->planner = std::make_unique<HybridAStar>(*p->world, p->scenario.planner);
    p->request = plan_request(p->scenario);
    p->result = p->planner->plan(p->request);
  }
  return *p;
}

void BM_CheckPath(benchmark::State& state, const std::string& name) {
  const Planned& p = planned(name);
  if (!p.result.success) state.SkipWithError("no path");
  for (auto _ : state) {
    auto wrong = check_path(p.result.path, p.request.start, p.request.start_mode, p.request.goal, *p.world);
    benchmark::DoNotOptimize(wrong);
  }
  state.counters["path_m"] = p.result.path.metrics.length;
}

void BM_Trajectory(benchmark::State& state, const std::string& name) {
  const Planned& p = planned(name);
  if (!p.result.success) state.SkipWithError("no path");
  for (auto _ : state) {
    trajectory::Trajectory t = trajectory::make_trajectory(p.result.path, *p.world, p.scenario.trajectory);
    benchmark::DoNotOptimize(t);
  }
  state.counters["samples"] = static_cast<double>(
      trajectory::make_trajectory(p.result.path, *p.world, p.scenario.trajectory).samples.size());
}

void BM_Plan(benchmark::State& state, const std::string& name) {
  const Planned& p = planned(name);
  for (auto _ : state) {
    PlanResult r = p.planner->plan(p.request);
    benchmark::DoNotOptimize(r);
  }
}

#define QS_SCENARIO(name)                                                                   \
  BENCHMARK_CAPTURE(BM_CheckPath, name, std::string(#name).replace(4, 1, "-"))->Unit(benchmark::kMicrosecond); \
  BENCHMARK_CAPTURE(BM_Trajectory, name, std::string(#name).replace(4, 1, "-"))->Unit(benchmark::kMicrosecond); \
  BENCHMARK_CAPTURE(BM_Plan, name, std::string(#name).replace(4, 1, "-"))->Unit(benchmark::kMillisecond)

QS_SCENARIO(env1_s1);
QS_SCENARIO(env1_s2);
QS_SCENARIO(env1_s3);
QS_SCENARIO(env2_s1);
QS_SCENARIO(env2_s2);
QS_SCENARIO(env2_s3);

}  // namespace
}  // namespace quadsteer
