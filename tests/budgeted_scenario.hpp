// A scenario file as the tests plan it: only the expansion budgets end its searches.
#pragma once

#include <string>

#include "quadsteer/common/limits.hpp"
#include "quadsteer/io/scenario_json.hpp"

namespace quadsteer::testing {

/// The largest time limit a planner accepts (about 2.8 hours): far beyond any search a test runs, so only the
/// expansion budgets end it and what the test compares does not depend on the machine's speed or load.
inline constexpr double kNoTimeLimitMs = limits::kTimeLimitMs.hi;

/// The file's scenario with time_limit_ms at kNoTimeLimitMs. A file's own limit (20 s for the demos,
/// 5 s by default) makes what a search finds depend on the machine's speed: under the sanitizers, beside two
/// browser-test runs (load average 30 on 2 cores), demo-spin's search ran past 20 s in one of two plans that a
/// test expected to expand the same nodes (12 004 against 10 930).
inline Scenario load_budgeted_scenario(const std::string& file) {
  Scenario s = io::load_scenario_file(file).scenario;
  s.planner.time_limit_ms = kNoTimeLimitMs;
  return s;
}

}  // namespace quadsteer::testing
