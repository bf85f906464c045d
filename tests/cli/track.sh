#!/usr/bin/env bash
# quadsteer track: exit codes 0/1/2, the summary line, the --out JSON's "tracking" keys and how its metrics agree with its
# samples (docs/result-format.md), the CSV, the SVG, determinism per seed, --noise none, --raw; and bench --track.
# Usage: track.sh QUADSTEER_BINARY SOURCE_DIR
source "$(dirname "$0")/common.bash" "$@"

open_scenario tiny-open > open.json
walled_scenario tiny-walled '{"xy_resolution": 0.2, "theta_bins": 36}' > walled.json

# --- success: exit 0, one summary line, JSON/CSV/SVG written --------------------------------------
expect_exit 0 "$Q" track open.json --out result.json --csv track.csv --svg fig.svg
[[ $(wc -l < out.txt) == 1 ]] || fail "summary is not one line: $(cat out.txt)"
grep -Eq '^tiny-open: tracked: success, mean lateral [0-9]+\.[0-9] cm \(max [0-9]+\.[0-9]\), mean longitudinal [0-9]+\.[0-9] cm \(max [0-9]+\.[0-9]\), mean heading [0-9]+\.[0-9]{2}° \(max [0-9]+\.[0-9]{2}\), goal error [0-9]+\.[0-9] cm, [0-9]+\.[0-9]{2} s against [0-9]+\.[0-9]{2} s planned, min clearance [0-9]+\.[0-9]{3} m, seed 1, noise default, [0-9.]+ ms$' out.txt \
  || fail "summary format: $(cat out.txt)"
[[ ! -s err.txt ]] || fail "stderr: $(cat err.txt)"
js "j.success === true && j.label === 'multi-modal' && j.format_version === 2 && 'trajectory' in j" \
   "(t => ['options', 'disturbances', 'steer_offsets_deg', 'steer_time_constants', 'sample_period', 'metrics', 'samples'].every(k => k in t) && Object.keys(t).length === 7)(j.tracking)" \
   "(o => o.seed === 1 && o.noise === 'default' && o.rate === 100 && o.goal_tolerance === 0.1 && typeof o.gains.lateral === 'number')(j.tracking.options)" \
   "j.tracking.steer_offsets_deg.length === 4 && j.tracking.steer_offsets_deg.every(d => typeof d === 'number' && d !== 0 && Math.abs(d) < 3)" \
   "['steer_offset', 'slip_mean', 'slip', 'position_noise', 'heading_noise', 'lag_mismatch', 'correlation_time'].every(k => typeof j.tracking.disturbances[k] === 'number')" \
   "j.tracking.steer_time_constants.length === 4 && j.tracking.steer_time_constants.every(c => c > 0 && c < 0.2)" \
   "j.tracking.options.push === null" \
   "(m => ['switches', 'goal_position_error', 'goal_heading_error', 'planned_time', 'completion_time', 'min_clearance', 'min_clearance_time', 'collision_time', 'time_ms'].every(k => typeof m[k] === 'number'))(j.tracking.metrics)" \
   "(m => ['settled', 'collision', 'success'].every(k => typeof m[k] === 'boolean') && m.success && m.settled && !m.collision)(j.tracking.metrics)" \
   "(m => [m.overall, m.near_switches, ...Object.values(m.per_mode)].every(e => Number.isInteger(e.steps) && ['mean_lateral', 'max_lateral', 'mean_longitudinal', 'max_longitudinal', 'mean_heading', 'max_heading'].every(k => e[k] >= 0)))(j.tracking.metrics)" \
   "(m => Object.values(m.per_mode).every(e => e.steps > 0) && Object.values(m.per_mode).reduce((a, e) => a + e.steps, 0) === m.overall.steps)(j.tracking.metrics)" \
   "Object.keys(j.tracking.metrics.per_mode).every(k => j.segments.some(s => s.mode === k))" \
   "j.tracking.metrics.switches === j.metrics.switches" \
   "Math.abs(j.tracking.metrics.planned_time - j.trajectory.metrics.execution_time) < 1e-9" \
   "j.tracking.metrics.completion_time >= j.tracking.metrics.planned_time - 0.5" \
   "j.tracking.metrics.goal_position_error <= j.tracking.options.goal_tolerance" \
   "j.tracking.samples.every(s => ['t', 'x', 'y', 'theta', 'lateral_error', 'longitudinal_error', 'heading_error'].every(k => typeof s[k] === 'number') && ['ackermann', 'lateral', 'parallel', 'spin'].includes(s.mode) && s.wheels_commanded.length === 4 && s.wheels_actual.length === 4)"
# The metrics agree with the samples: the samples are taken from the control steps the metrics average, every 0.05 s
# and at the last.
node -e '
  const t = JSON.parse(require("fs").readFileSync("result.json", "utf8")).tracking, s = t.samples, m = t.metrics.overall;
  const problems = [];
  if (s.length < 10 || s[0].t !== 0) problems.push(`samples: ${s.length}, first at ${s[0].t}`);
  // Every sample_period, and the last where the run ends (at rest at completion_time), within one period of the one before.
  s.forEach((x, i) => {
    if (i === 0 || i === s.length - 1) return;
    if (Math.abs(x.t - s[i - 1].t - t.sample_period) > 1e-9) problems.push(`t[${i}] = ${x.t}`);
  });
  const end = s[s.length - 1];
  if (end.t !== t.metrics.completion_time || end.t - s[s.length - 2].t > t.sample_period + 1e-9)
    problems.push(`last sample at ${end.t}, completion at ${t.metrics.completion_time}`);
  for (const [key, err] of [["lateral", "lateral_error"], ["longitudinal", "longitudinal_error"], ["heading", "heading_error"]]) {
    const values = s.map((x) => Math.abs(x[err]));
    const mean = values.reduce((a, v) => a + v, 0) / values.length, max = Math.max(...values);
    if (max > m["max_" + key] + 1e-12) problems.push(`a sample|s ${err} ${max} > max_${key} ${m["max_" + key]}`);
    if (Math.abs(mean - m["mean_" + key]) > 0.2 * m["max_" + key] + 1e-6)
      problems.push(`mean |${err}| over the samples ${mean}, metrics ${m["mean_" + key]}`);
  }
  const last = s[s.length - 1];
  if (last.t > t.metrics.completion_time + 1e-9) problems.push(`sample at ${last.t} after completion ${t.metrics.completion_time}`);
  if (problems.length) { console.error(problems.join("\n")); process.exit(1); }
' || fail "metrics disagree with the samples"
grep -q "mean lateral $(node -e 'const m = require("./result.json").tracking.metrics.overall; console.log((100 * m.mean_lateral).toFixed(1))') cm" out.txt \
  || fail "summary's mean lateral differs from result.json: $(cat out.txt)"
# The CSV: the JSON's samples, one row each, the same columns, no -0.
[[ $(head -1 track.csv) == "t,x,y,theta,mode,lateral_error,longitudinal_error,heading_error,fl_commanded,fr_commanded,rl_commanded,rr_commanded,fl_actual,fr_actual,rl_actual,rr_actual" ]] \
  || fail "CSV header: $(head -1 track.csv)"
node -e '
  const t = require("./result.json").tracking;
  const rows = require("fs").readFileSync("track.csv", "utf8").trim().split("\n").slice(1).map((l) => l.split(","));
  if (rows.length !== t.samples.length) { console.error(`${rows.length} rows, ${t.samples.length} samples`); process.exit(1); }
  rows.forEach((r, i) => {
    const s = t.samples[i];
    const want = [s.t, s.x, s.y, s.theta, s.mode, s.lateral_error, s.longitudinal_error, s.heading_error, ...s.wheels_commanded, ...s.wheels_actual];
    if (r.length !== 16 || r.some((c, k) => c === "-0" || (k === 4 ? c !== want[k] : Number(c) !== want[k]))) {
      console.error(`row ${i}: ${r.join(",")} against ${want.join(",")}`); process.exit(1);
    }
  });
' || fail "CSV differs from the JSON's samples"
# The SVG: the tracked path over the trajectory, its errors over time, the run in the header and the legend.
tail -1 fig.svg | grep -q '^</svg>$' || fail "SVG not closed"
grep -q 'class="tracked"' fig.svg && grep -q 'class="trajectory-speed"' fig.svg || fail "SVG has no tracked path over the trajectory"
grep -q 'class="error-plot"' fig.svg && grep -q 'class="lateral-error"' fig.svg || fail "SVG has no error plot"
grep -q '>Tracked (seed 1, noise default): success; ' fig.svg || fail "SVG header has no tracked line"
grep -q '>tracked robot (seed 1, noise default)<' fig.svg || fail "SVG legend has no tracked robot"
! grep -q 'class="tracked-collision"' fig.svg || fail "SVG marks a collision that did not happen"

# --- determinism: the same seed gives the same run, another seed another; --noise none -------------
cp result.json first.json
cp track.csv first.csv
expect_exit 0 "$Q" track open.json --out result.json --csv track.csv
cmp -s track.csv first.csv || fail "the same seed gave another CSV"
node -e '
  const strip = (f) => { const t = require(f).tracking; delete t.metrics.time_ms; return JSON.stringify(t); };
  if (strip("./result.json") !== strip("./first.json")) process.exit(1);
' || fail "the same seed gave another tracking result"
expect_exit 0 "$Q" track open.json --seed 2 --out result.json
grep -q ', seed 2, noise default, ' out.txt || fail "seed 2 summary: $(cat out.txt)"
node -e '
  const a = require("./first.json").tracking, b = require("./result.json").tracking;
  if (b.options.seed !== 2 || JSON.stringify(a.samples) === JSON.stringify(b.samples) ||
      JSON.stringify(a.steer_offsets_deg) === JSON.stringify(b.steer_offsets_deg)) process.exit(1);
' || fail "seed 2 gave the same run as seed 1"
expect_exit 0 "$Q" track open.json --noise none --out result.json
grep -q ', seed 1, noise none, ' out.txt || fail "noise none summary: $(cat out.txt)"
js "j.tracking.options.noise === 'none'" \
   "j.tracking.steer_offsets_deg.every(d => d === 0)" \
   "(d => d.steer_offset === 0 && d.slip_mean === 0 && d.slip === 0 && d.position_noise === 0 && d.heading_noise === 0 && d.lag_mismatch === 0)(j.tracking.disturbances)" \
   "j.tracking.steer_time_constants.every(c => c === j.tracking.options.steer_time_constant)"
# --options, with --seed and --noise over its keys; the JSON records what was used.
expect_exit 0 "$Q" track open.json --options '{"seed": 5, "noise": "none", "rate": 200, "sample_period": 0.1, "gains": {"lateral": 20}}' --seed 3 --out result.json
js "(o => o.seed === 3 && o.noise === 'none' && o.rate === 200 && o.sample_period === 0.1 && o.gains.lateral === 20 && o.gains.heading === 10)(j.tracking.options)" \
   "j.tracking.sample_period === 0.1 && Math.abs(j.tracking.samples[1].t - 0.1) < 1e-12"
# A push: the true pose jumps 10 cm sideways at t = 1 s, and the robot recovers.
expect_exit 0 "$Q" track open.json --noise none --options '{"push": {"time": 1, "lateral": 0.1}}' --out result.json
js "JSON.stringify(j.tracking.options.push) === JSON.stringify({heading: 0, lateral: 0.1, longitudinal: 0, time: 1})" \
   "(s => s.filter(x => x.t < 0.99).every(x => Math.abs(x.lateral_error) < 0.01) && s.some(x => x.t >= 1 && Math.abs(x.lateral_error) > 0.09))(j.tracking.samples)" \
   "Math.abs(j.tracking.samples[j.tracking.samples.length - 1].lateral_error) < 0.02 && j.tracking.metrics.success"
# --raw tracks the unsmoothed path.
expect_exit 0 "$Q" track open.json --raw --out result.json
grep -q '^tiny-open: tracked the raw path: success, ' out.txt || fail "raw summary: $(cat out.txt)"
js "j.trajectory.metrics.smoothed_segments === 0" \
   "Math.abs(j.tracking.metrics.planned_time - j.trajectory.metrics.raw_execution_time) < 1e-9"

# --- failures: exit 1, the line says why, the outputs are still written ---------------------------
expect_exit 1 "$Q" track open.json --options '{"goal_tolerance": 0.001}' --out result.json
grep -Eq '^tiny-open: tracked: failed \(goal error [0-9.]+ cm above the tolerance 0\.1 cm\), mean lateral ' out.txt \
  || fail "goal-missed summary: $(cat out.txt)"
js "j.tracking.metrics.success === false && j.tracking.metrics.goal_position_error > 0.001 && j.tracking.options.goal_tolerance === 0.001"
# Without any feedback the robot drifts into the block it passes (or far from the goal).
expect_exit 1 "$Q" track open.json --noise high --options '{"gains": {"along": 0, "lateral": 0, "heading": 0}}' --svg fail.svg
grep -Eq '^tiny-open: tracked: failed \((collision at t = [0-9.]+ s|goal error)' out.txt || fail "drift summary: $(cat out.txt)"
if grep -q 'collision at' out.txt; then
  grep -q 'class="tracked-collision"' fail.svg || fail "SVG does not mark the collision"
fi
# A plan that fails leaves nothing to track: exit 1, the plan's reason, --out without "tracking", the CSV header only.
expect_exit 1 "$Q" track walled.json --out result.json --csv track.csv --svg walled.svg
grep -q '^tiny-walled: no path (no_path), .*; nothing to track$' out.txt || fail "no-plan summary: $(cat out.txt)"
js "j.success === false && !('tracking' in j)"
[[ $(cat track.csv) == "$(head -1 first.csv)" ]] || fail "CSV of no run is not the header alone"
tail -1 walled.svg | grep -q '^</svg>$' || fail "SVG of a failed plan not closed"

# --- bad input: exit 2 with the option and the JSON path, before any planning ---------------------
bad() {  # bad EXPECTED_STDERR_LINE ARGS…
  local want="$1"; shift
  expect_exit 2 "$Q" track "$@"
  grep -qxF -- "$want" err.txt || fail "expected \"$want\" for $*; got: $(cat err.txt)"
  [[ ! -s out.txt ]] || fail "planned despite bad input ($*): $(cat out.txt)"
}
bad 'error: --noise: must be "none", "default" or "high", got the string "loud"' open.json --noise loud
bad 'error: --seed: must be a whole number from 0 to 9007199254740992 (2^53), got the number -1' open.json --seed -1
bad 'error: --seed: must be a whole number from 0 to 9007199254740992 (2^53), got the string "abc"' open.json --seed abc
bad 'error: --seed: must be a whole number from 0 to 9007199254740992 (2^53), got the number 1.5' open.json --seed 1.5
bad 'error: --seed: must be a whole number from 0 to 9007199254740992 (2^53), got the number 9007199254740993' open.json --seed 9007199254740993
bad 'error: --options: options.rate: must be from 10 to 1000, got 5' open.json --options '{"rate": 5}'
bad 'error: --options: options.gains.yaw: must be from 0 to 1000, got -1' open.json --options '{"gains": {"yaw": -1}}'
bad 'error: --options: options.rat: unknown key; did you mean "rate"?' open.json --options '{"rat": 100}'
bad 'error: --options: options.noise: must be "none", "default" or "high", got the string "loud"' open.json --options '{"noise": "loud"}'
bad 'error: --options: options.sample_period: must be a number, got the string "fast"' open.json --options '{"sample_period": "fast"}'
bad 'error: --options: options: must be an object, got an array' open.json --options '[1]'
expect_exit 2 "$Q" track open.json --options '{"rate": 5, "seed": -1}'
[[ $(grep -c '^error: --options: options\.' err.txt) == 2 ]] || fail "two bad options, not two errors: $(cat err.txt)"
expect_exit 2 "$Q" track open.json --options '{rate: 5}'
grep -q '^error: --options: not valid JSON: parse error at line 1, column 2: ' err.txt || fail "invalid JSON: $(cat err.txt)"
bad "error: --out: cannot write 'nowhere/result.json': folder 'nowhere' does not exist" open.json --out nowhere/result.json
bad "error: --svg: cannot write 'nowhere/fig.svg': folder 'nowhere' does not exist" open.json --svg nowhere/fig.svg
expect_exit 2 "$Q" track missing.json
grep -q '^error: missing.json: cannot read file' err.txt || fail "missing scenario: $(cat err.txt)"
expect_exit 2 "$Q" track open.json --modes ackermann,sideways
grep -q 'error: --modes: unknown mode "sideways"' err.txt || fail "--modes override: $(cat err.txt)"

# --- bench --track: the raw path and the smoothed trajectory of each plan, deterministic but for ms -
open_scenario one > one.json
walled_scenario two '{"xy_resolution": 0.2, "theta_bins": 36}' > two.json
expect_exit 0 "$Q" bench --track one.json two.json --repeat 2
grep -q '^\[1/2\] one: raw ok, smoothed ok$' err.txt || fail "bench --track progress: $(cat err.txt)"
grep -q '^\[2/2\] two: no plan (no_path)$' err.txt || fail "bench --track progress: $(cat err.txt)"
grep -q '^| Scenario | raw: result | raw: mean lat \[cm\] | raw: max lat \[cm\] | raw: mean long \[cm\] | raw: max long \[cm\] | raw: goal err \[cm\] | raw: completion \[s\] | raw: planned \[s\] | smoothed: result | ' out.txt \
  || fail "bench --track header: $(head -1 out.txt)"
grep -Eq '^\| one \| ok( \| [0-9]+\.[0-9]{2}){7} \| ok( \| [0-9]+\.[0-9]{2}){7} \| [0-9.]+ / [0-9.]+ \|$' out.txt || fail "bench --track row: $(cat out.txt)"
grep -q '^| two (no_path) | – |' out.txt || fail "bench --track failed row: $(cat out.txt)"
sed 's/| [0-9.]* \/ [0-9.]* |$//' out.txt > table1.txt
expect_exit 0 "$Q" bench --track one.json two.json --repeat 1
sed 's/| [0-9.]* \/ [0-9.]* |$//' out.txt | sed 's/median of 1 run/median of 2 runs/' | cmp -s - table1.txt || fail "bench --track is not deterministic"
expect_exit 0 "$Q" bench --track one.json --json
cp out.txt result.json
js "j.repeat === 5 && j.options.seed === 1 && j.options.noise === 'default' && j.scenarios.length === 1" \
   "(s => s.scenario === 'one' && s.success && s.raw.success && s.smoothed.success && typeof s.raw.median_ms === 'number')(j.scenarios[0])" \
   "(s => s.smoothed.planned_time <= s.raw.planned_time && s.raw.overall.steps > 0)(j.scenarios[0])"
# The smoothed run is the one `track` makes, the raw run the one of `track --raw`.
expect_exit 0 "$Q" track one.json --out smoothed.out
expect_exit 0 "$Q" track one.json --raw --out raw.out
node -e '
  const b = require("./result.json").scenarios[0];
  for (const run of ["smoothed", "raw"]) {
    const t = JSON.parse(require("fs").readFileSync(run + ".out", "utf8")).tracking.metrics;
    delete b[run].time_ms; delete b[run].median_ms; delete t.time_ms;
    if (JSON.stringify(b[run]) !== JSON.stringify(t)) { console.error(run, b[run], t); process.exit(1); }
  }
' || fail "bench --track differs from track"
echo "track: ok"
