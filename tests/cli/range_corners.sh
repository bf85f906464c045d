#!/usr/bin/env bash
# Every corner of the accepted ranges (core/include/quadsteer/common/limits.hpp, docs/scenario-format.md) plans: each
# robot and planner value at its lowest and its highest accepted setting, one at a time, on env2-s2, and a few
# mode sets. Each plan must end in a path (exit 0) or none (exit 3): never bad input (the value is accepted),
# never an internal error, and — run under the sanitizers too — never a report.
# Usage: range_corners.sh QUADSTEER_BINARY SOURCE_DIR
source "$(dirname "$0")/common.bash" "$@"

node - "$SRC/scenarios/env2-s2.json" >/dev/null <<'JS'
const fs = require('fs');
const base = JSON.parse(fs.readFileSync(process.argv[2], 'utf8'));
base.planner = { ...base.planner, time_limit_ms: 400, max_expansions: 3000 };
const robot = {
  length: [0.05, 50], width: [0.05, 50], wheelbase: [0.02, 50], track: [0.02, 50], max_steer_deg: [1, 85],
  max_steer_rate_deg: [1, 3600], v_ref: [0.01, 30], dt: [0.01, 10], t_switch: [0, 60], a_max: [0.01, 50],
};
const planner = {
  xy_resolution: [0.005, 100], spin_step_deg: [0.5, 90], heuristic_weight: [1, 100], heuristic_weight_max: [1, 100],
  reverse_penalty: [0, 1e4], steer_penalty: [0, 1e4], steer_change_penalty: [0, 1e4], direction_change_penalty: [0, 1e4],
  analytic_expansion_distance: [0, 1e6], analytic_expansion_ratio: [0.1, 1e6], improvement_ratio: [0, 1e9],
  time_limit_ms: [1], theta_bins: [8, 3600], steer_samples: [1, 101], parallel_directions: [4, 360],
  connection_curves: [1, 4], max_expansions: [1], improvement_min_expansions: [0, 2147483647], max_gap: [0, 1],
  refine_reach: [0, 100],
};
const write = (name, s) => fs.writeFileSync(`${name}.json`, JSON.stringify(s));
let n = 0;
// The step v_ref·dt must be at least planner.xy_resolution (0.1 m here): the slowest speed and the shortest
// sampling time are tried with the other at its top.
const partner = { v_ref: { dt: 10 }, dt: { v_ref: 30 } };
for (const [k, vs] of Object.entries(robot))
  for (const v of vs) write(`robot-${k}-${v}`, { ...base, robot: { ...(v === vs[0] ? partner[k] : {}), [k]: v } }), n++;
for (const [k, vs] of Object.entries(planner))
  for (const v of vs) {
    const robot = k === 'xy_resolution' && v > 1 ? { v_ref: 30, dt: 10 } : undefined;  // a step as long as the cell
    write(`planner-${k}-${v}`, { ...base, robot, planner: { ...base.planner, [k]: v } }), n++;
  }
for (const modes of [['spin'], ['parallel'], ['lateral'], ['ackermann', 'spin'], ['ackermann', 'lateral', 'parallel', 'spin']])
  write(`modes-${modes.join('-')}`, { ...base, start: { ...base.start, mode: modes[0] }, planner: { ...base.planner, modes } }), n++;
console.log(n);
JS

count=0
failures=()
for f in *.json; do
  count=$((count + 1))
  rc=0
  timeout 120 "$Q" plan "$f" >out.txt 2>err.txt || rc=$?
  if [[ "$rc" != 0 && "$rc" != 3 ]]; then failures+=("$f: exit $rc: $(head -c 300 err.txt)"); fi
done
(( count >= 55 )) || fail "only $count corner cases"
if (( ${#failures[@]} > 0 )); then
  printf 'FAIL: %s\n' "${failures[@]}" >&2
  fail "${#failures[@]} of $count range corners did not plan"
fi
echo "range corners: all $count planned (path or no path)"
