#!/usr/bin/env bash
# quadsteer plan: exit codes 0/2/3, the --out JSON keys (docs/result-format.md), CSV rows, SVG, overrides.
# Usage: plan.sh QUADSTEER_BINARY SOURCE_DIR
source "$(dirname "$0")/common.bash" "$@"

# js EXPR…: evaluates each EXPR with `j` = the parsed result.json (one node process) and fails unless all are truthy.
js() {
  node -e '
    const j = JSON.parse(require("fs").readFileSync("result.json", "utf8"));
    for (const e of process.argv.slice(1)) if (!eval(e)) { console.error("false: " + e); process.exit(1); }
  ' "$@" || fail "result.json check"
}

open_scenario tiny-open > open.json
walled_scenario tiny-walled '{"xy_resolution": 0.2, "theta_bins": 36}' > walled.json
sed 's/"theta": 0}, "goal"/"theta": 0, "mode": "lateral"}, "goal"/' open.json > lateral-start.json

# --- success: exit 0, one summary line, JSON/CSV/SVG written --------------------------------------
expect_exit 0 "$Q" plan open.json --out result.json --csv path.csv --svg fig.svg
[[ $(wc -l < out.txt) == 1 ]] || fail "summary is not one line: $(cat out.txt)"
grep -q '^tiny-open: success, length [0-9.]* m, cost [0-9.]*, [0-9]* switch\(es\)\?, [0-9]* reversals\?, [0-9]* expansions, [0-9.]* ms (first path [0-9.]* at [0-9]* expansions\?; [a-z ]*)$' out.txt \
  || fail "summary format: $(cat out.txt)"
js "['format_version', 'success', 'reason', 'scenario', 'label', 'modes', 'metrics', 'segments', 'waypoints'].every(k => k in j)" \
   "j.success === true && j.reason === 'none' && j.scenario === 'tiny-open' && j.label === 'multi-modal'" \
   "JSON.stringify(j.modes) === JSON.stringify(['ackermann', 'lateral', 'parallel'])" \
   "['length', 'cost', 'switches', 'reversals', 'expansions', 'time_ms'].every(k => typeof j.metrics[k] === 'number')" \
   "j.segments.length > 0 && j.segments.every(s => typeof s.mode === 'string' && Math.abs(s.direction) === 1 && s.length >= 0)" \
   "j.waypoints.length > 1 && j.waypoints.every(w => w.wheels.length === 4 && ['x','y','theta','mode','direction','steer','s'].every(k => k in w))" \
   "j.waypoints[j.waypoints.length - 1].s === j.metrics.length" \
   "!('trace' in j)" \
   "j.format_version === 2" \
   "(t => t.length + t.reverse + t.steer + t.steer_change + t.direction_change + t.switch)(j.metrics.cost_terms) === j.metrics.cost" \
   "j.segments.every(s => typeof s.cost === 'number' && typeof s.cost_terms.switch === 'number')" \
   "j.metrics.first_solution.cost >= j.metrics.cost && j.metrics.first_solution.expansions >= 1" \
   "['none', 'improvement', 'expansions', 'time'].includes(j.metrics.stopped_by)" \
   "['search', 'single_mode'].includes(j.metrics.produced_by)" \
   "JSON.stringify(j.searches.main.modes) === JSON.stringify(['ackermann', 'lateral', 'parallel'])" \
   "JSON.stringify(j.searches.single_mode.modes) === JSON.stringify(['ackermann'])"
waypoints=$(grep -c '"wheels"' result.json)
[[ $(head -1 path.csv) == "s,x,y,theta,mode,direction,steer,fl_angle,fl_speed,fr_angle,fr_speed,rl_angle,rl_speed,rr_angle,rr_speed" ]] \
  || fail "CSV header: $(head -1 path.csv)"
[[ $(( $(wc -l < path.csv) - 1 )) == "$waypoints" ]] || fail "CSV rows $(( $(wc -l < path.csv) - 1 )) != $waypoints waypoints"
head -c 200 fig.svg | grep -q '<svg xmlns="http://www.w3.org/2000/svg"' || fail "SVG header"
grep -q 'class="run mode-' fig.svg || fail "SVG has no path run"
grep -q 'class="baseline"' fig.svg || fail "SVG has no baseline"
tail -1 fig.svg | grep -q '^</svg>$' || fail "SVG not closed"

# --- overrides, --trace, --baseline ----------------------------------------------------------------
expect_exit 0 "$Q" plan open.json --modes ackermann,parallel --heuristic admissible --mode-selection all --trace --out result.json
js "JSON.stringify(j.modes) === JSON.stringify(['ackermann', 'parallel'])" \
   "Array.isArray(j.trace) && j.trace.length > 0 && j.trace[0].parent === -1"
expect_exit 0 "$Q" plan open.json --baseline --out result.json
js "JSON.stringify(j.modes) === JSON.stringify(['ackermann']) && j.label === 'baseline'" \
   "!('single_mode' in j.searches)"
# The baseline starts in ackermann even when the scenario starts in another mode.
expect_exit 0 "$Q" plan lateral-start.json --baseline --out result.json
js "j.waypoints.every(w => w.mode === 'ackermann')"

# --- no path: exit 3, the JSON still written ---------------------------------------------------------
rm -f result.json
expect_exit 3 "$Q" plan walled.json --out result.json
grep -q '^tiny-walled: no path (' out.txt || fail "failure summary: $(cat out.txt)"
js "j.success === false && ['no_path', 'budget_exhausted'].includes(j.reason) && j.waypoints.length === 0"

# --- bad input: exit 2, the message names the option ---------------------------------------------
expect_exit 2 "$Q" plan open.json --modes ackermann,sideways
grep -q -- '--modes' err.txt && grep -q 'sideways' err.txt || fail "bad --modes message: $(cat err.txt)"
expect_exit 2 "$Q" plan open.json --modes ""
grep -q -- '--modes' err.txt || fail "empty --modes message: $(cat err.txt)"
expect_exit 2 "$Q" plan open.json --heuristic fast
grep -q -- '--heuristic' err.txt || fail "bad --heuristic message: $(cat err.txt)"
expect_exit 2 "$Q" plan open.json --mode-selection some
grep -q -- '--mode-selection' err.txt || fail "bad --mode-selection message: $(cat err.txt)"
expect_exit 2 "$Q" plan lateral-start.json --modes ackermann,parallel
grep -q -- '--modes' err.txt && grep -q 'start.mode' err.txt || fail "disabled start mode message: $(cat err.txt)"
expect_exit 2 "$Q" plan open.json --baseline --modes lateral
expect_exit 2 "$Q" plan missing.json
expect_exit 2 "$Q" plan
expect_exit 2 "$Q" plan open.json --no-such-option
expect_exit 0 "$Q" plan --help
grep -q -- '--mode-selection' out.txt || fail "help lists the options"

echo "plan.sh: all checks passed"
