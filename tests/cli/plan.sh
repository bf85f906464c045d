#!/usr/bin/env bash
# quadsteer plan: exit codes 0/2/3, the --out JSON keys (docs/result-format.md), CSV rows, SVG, overrides.
# Usage: plan.sh QUADSTEER_BINARY SOURCE_DIR
source "$(dirname "$0")/common.bash" "$@"

open_scenario tiny-open > open.json
walled_scenario tiny-walled '{"xy_resolution": 0.2, "theta_bins": 36}' > walled.json
sed 's/"theta": 0}, "goal"/"theta": 0, "mode": "lateral"}, "goal"/' open.json > lateral-start.json

# --- success: exit 0, one summary line, JSON/CSV/SVG written --------------------------------------
expect_exit 0 "$Q" plan open.json --out result.json --csv path.csv --svg fig.svg
[[ $(wc -l < out.txt) == 1 ]] || fail "summary is not one line: $(cat out.txt)"
grep -q '^tiny-open: success, length [0-9.]* m, cost [0-9.]* (within [0-9.]* % of the best possible, proved), [0-9]* switch\(es\)\?, [0-9]* reversals\?, [0-9]* expansions, [0-9.]* ms (first path [0-9.]* at [0-9]* expansions\?; [a-z ]*); drives in [0-9.]* s (raw path [0-9.]* s), [0-9]* of [0-9]* segments smoothed$' out.txt \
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
waypoints=$(node -e 'console.log(JSON.parse(require("fs").readFileSync("result.json", "utf8")).waypoints.length)')
[[ $(head -1 path.csv) == "s,x,y,theta,mode,direction,steer,fl_angle,fl_speed,fr_angle,fr_speed,rl_angle,rl_speed,rr_angle,rr_speed" ]] \
  || fail "CSV header: $(head -1 path.csv)"
[[ $(( $(wc -l < path.csv) - 1 )) == "$waypoints" ]] || fail "CSV rows $(( $(wc -l < path.csv) - 1 )) != $waypoints waypoints"
head -c 200 fig.svg | grep -q '<svg xmlns="http://www.w3.org/2000/svg"' || fail "SVG header"
grep -q 'class="run mode-' fig.svg || fail "SVG has no path run"
grep -q 'class="baseline"' fig.svg || fail "SVG has no baseline"
tail -1 fig.svg | grep -q '^</svg>$' || fail "SVG not closed"
# The trajectory in the figure: outlined in its mode's colour and filled by speed on the map, the speed and steering-rate
# plots below it, and the execution times of both planners, the multi-modal one as in result.json.
grep -q 'class="trajectory-outline mode-' fig.svg || fail "SVG has no trajectory outline"
grep -q 'class="trajectory-speed"' fig.svg || fail "SVG has no speed-coloured trajectory"
grep -q 'class="speed-plot"' fig.svg && grep -q 'class="rate-plot"' fig.svg || fail "SVG has no speed and rate plots"
[[ $(grep -c 'class="wheel-rate wheel-' fig.svg) == 4 ]] || fail "SVG: expected 4 wheel-rate lines"
grep -q '>v_max 1.00 m/s<' fig.svg || fail "SVG has no v_max line label"
grep -q '>+6.28 rad/s<' fig.svg || fail "SVG has no steering-rate limit label"
grep -q '>time \[s\]<' fig.svg || fail "SVG: time axis not labelled"
grep -Eq '>Execution time, Hybrid A\*: [0-9]+\.[0-9][0-9] s \(raw path [0-9]+\.[0-9][0-9] s' fig.svg || fail "SVG: baseline execution time"
node -e '
  const j = JSON.parse(require("fs").readFileSync("result.json", "utf8"));
  const svg = require("fs").readFileSync("fig.svg", "utf8");
  const m = svg.match(/>Execution time, Multi-modal Hybrid A\*: ([0-9.]+) s \(raw path ([0-9.]+) s/);
  const t = j.trajectory.metrics;
  if (!m || Math.abs(m[1] - t.execution_time) > 0.0051 || Math.abs(m[2] - t.raw_execution_time) > 0.0051 ||
      !(+m[1] > 0 && +m[1] <= +m[2])) { console.error(m && m[0], t); process.exit(1); }
' || fail "SVG execution time differs from result.json"
# Without a trajectory (turned off, or no path) the figure is drawn as before: no trajectory, no plots.
expect_exit 0 "$Q" plan open.json --no-trajectory --svg plain.svg
grep -q 'class="run mode-' plain.svg || fail "SVG without trajectory has no path run"
! grep -Eq 'class="(trajectory-|speed-plot|rate-plot)|Execution time' plain.svg || fail "SVG without trajectory shows one"
expect_exit 3 "$Q" plan walled.json --svg failed.svg
! grep -Eq 'class="(trajectory-|speed-plot|rate-plot)|Execution time' failed.svg || fail "SVG of a failed plan shows a trajectory"
tail -1 failed.svg | grep -q '^</svg>$' || fail "SVG of a failed plan not closed"

# --- overrides, --trace, --baseline ----------------------------------------------------------------
expect_exit 0 "$Q" plan open.json --modes ackermann,parallel --heuristic admissible --mode-selection all --trace --out result.json
js "JSON.stringify(j.modes) === JSON.stringify(['ackermann', 'parallel'])" \
   "Array.isArray(j.trace) && j.trace.length > 0 && j.trace[0].parent === -1"
expect_exit 0 "$Q" plan open.json --baseline --out result.json
js "JSON.stringify(j.modes) === JSON.stringify(['ackermann']) && j.label === 'baseline'" \
   "!('single_mode' in j.searches)"
# --objective time: the line gives the driving time, the result says what was minimised, and its drive_time is the
# trajectory's raw time; the baseline too.
expect_exit 0 "$Q" plan open.json --objective time --out result.json
grep -Eq 'drive time [0-9.]+ s \(within [0-9.]+ % of the fastest possible, proved\)' out.txt || fail "time summary: $(cat out.txt)"
js "j.metrics.objective === 'time' && Math.abs(j.metrics.drive_time - j.trajectory.metrics.raw_execution_time) < 1e-9" \
   "j.metrics.lower_bound <= j.metrics.drive_time && j.refinement.drive_time_after <= j.refinement.drive_time_before"
expect_exit 0 "$Q" plan open.json --objective time --baseline --out result.json
js "j.metrics.objective === 'time' && j.label === 'baseline' && Math.abs(j.metrics.drive_time - j.trajectory.metrics.raw_execution_time) < 1e-9"
expect_exit 0 "$Q" plan open.json --out result.json
js "j.metrics.objective === 'cost' && j.metrics.drive_time > 0"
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
expect_exit 2 "$Q" plan open.json --objective fast
grep -q -- '--objective' err.txt && grep -q '"cost" or "time"' err.txt || fail "bad --objective message: $(cat err.txt)"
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
