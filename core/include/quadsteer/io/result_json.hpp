// Plan results as JSON (schema: docs/result-format.md): success and failure reason, metrics of the paper's
// Table III, segments, dense waypoints with the four wheel states, and optionally the search trace.
// Doubles are written with the shortest text that parses back to the same double (up to 17 digits), so
// a result compared across builds (native, WASM) differs only where the computation itself differs.
#pragma once

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "quadsteer/plan/planner.hpp"
#include "quadsteer/plan/scenario.hpp"

namespace quadsteer::io {

/// Version of the result schema, written as "format_version"; bumped on incompatible changes.
constexpr int kResultFormatVersion = 2;

/// The result as JSON. `scenario` is the problem as planned: its name and planner.modes (after any
/// override, e.g. modes = [ackermann] for the baseline) are recorded. `label` names the planner run
/// ("multi-modal", "baseline", …) and is written as "label" (omitted when empty). The "trace" key is
/// present only when the result carries a trace.
nlohmann::json plan_result_to_json(const PlanResult& result, const Scenario& scenario, const std::string& label = "");

/// plan_result_to_json dumped as text: `indent` < 0 gives one line, otherwise pretty-printed. Ends with '\n'.
std::string plan_result_to_string(const PlanResult& result, const Scenario& scenario, const std::string& label = "",
                                  int indent = 2);

}  // namespace quadsteer::io
