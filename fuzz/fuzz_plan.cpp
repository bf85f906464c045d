// libFuzzer target 2: parse, then plan whatever the reader accepts, on a small budget, and check every success
// without trusting the planner's own check, with the check `quadsteer sweep` runs (tools/independent_check.hpp):
// start, goal region and mode, every waypoint inside the map and off every obstacle's exact shape, spacing, cost.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "quadsteer/io/scenario_json.hpp"
#include "quadsteer/plan/planner.hpp"
#include "quadsteer/tools/independent_check.hpp"

using namespace quadsteer;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  io::ScenarioLoad load;
  try {
    load = io::parse_scenario(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.json", "/nonexistent");
  } catch (const InputError&) {
    return 0;
  }
  Scenario& s = load.scenario;
  // Small problems and budgets, so that the fuzzer tries many: a large map's set-up alone takes 100s of ms.
  if (s.map.width / s.map.resolution * (s.map.height / s.map.resolution) > 250000.0) return 0;
  s.planner.max_expansions = std::min(s.planner.max_expansions, 2000);
  s.planner.time_limit_ms = std::min(s.planner.time_limit_ms, 500.0);
  s.planner.trace_limit = std::min(s.planner.trace_limit, 100);
  const PlanResult r = plan_scenario(s);
  if (r.success) {
    std::string wrong = tools::independent_check(s, r.path);
    if (wrong.empty() && r.trajectory) wrong = tools::independent_trajectory_check(s, r.path, *r.trajectory);
    if (!wrong.empty()) {
      std::fprintf(stderr, "a successful plan of '%s' fails the independent check: %s\n", s.name.c_str(), wrong.c_str());
      std::abort();
    }
  }
  if (!r.success && r.reason == FailureReason::invalid_path) {
    std::fprintf(stderr, "the planner's own check refused its path: %s\n", r.message.c_str());
    std::abort();
  }
  return 0;
}
