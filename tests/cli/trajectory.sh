#!/usr/bin/env bash
# quadsteer plan and the trajectory back-end: "trajectory" in --out, --trajectory-csv (docs/result-format.md),
# --no-trajectory, the scenario's "trajectory" options and their errors.
# Usage: trajectory.sh QUADSTEER_BINARY SOURCE_DIR
source "$(dirname "$0")/common.bash" "$@"

open_scenario tiny-open > open.json

# --- the trajectory is in the result by default, and its CSV has one row per sample --------------------------
expect_exit 0 "$Q" plan open.json --out result.json --trajectory-csv traj.csv
grep -q '; drives in [0-9.]* s (raw path [0-9.]* s), [0-9]* of [0-9]* segments smoothed$' out.txt || fail "summary: $(cat out.txt)"
js "'trajectory' in j" \
   "['limits', 'sample_period', 'requested_sample_period', 'metrics', 'segments', 'samples'].every(k => k in j.trajectory)" \
   "j.trajectory.samples[0].t === 0 && j.trajectory.samples.at(-1).t === j.trajectory.metrics.execution_time" \
   "j.trajectory.metrics.execution_time <= j.trajectory.metrics.raw_execution_time" \
   "j.trajectory.samples.every(s => Math.abs(s.v) <= j.trajectory.limits.v_max * (1 + 1e-12))" \
   "j.trajectory.samples.every(s => ['drive', 'switch', 'steer'].includes(s.phase) && s.wheels.length === 4)" \
   "Math.hypot(j.trajectory.samples.at(-1).x - j.waypoints.at(-1).x, j.trajectory.samples.at(-1).y - j.waypoints.at(-1).y) < 1e-9"
samples=$(node -e 'console.log(JSON.parse(require("fs").readFileSync("result.json", "utf8")).trajectory.samples.length)')
[[ $(head -1 traj.csv) == "t,x,y,theta,mode,direction,phase,segment,s,v,a,vx,vy,omega,fl_angle,fl_rate,fl_speed,fr_angle,fr_rate,fr_speed,rl_angle,rl_rate,rl_speed,rr_angle,rr_rate,rr_speed" ]] \
  || fail "trajectory CSV header: $(head -1 traj.csv)"
[[ $(($(wc -l < traj.csv) - 1)) == "$samples" ]] || fail "trajectory CSV rows $(wc -l < traj.csv) for $samples samples"
# The CSV's numbers are the JSON's, exactly (the same shortest round-trip text).
node -e '
  const fs = require("fs");
  const j = JSON.parse(fs.readFileSync("result.json", "utf8")).trajectory.samples;
  const rows = fs.readFileSync("traj.csv", "utf8").trim().split("\n").slice(1).map((l) => l.split(","));
  rows.forEach((r, i) => {
    if (Number(r[0]) !== j[i].t || Number(r[1]) !== j[i].x || Number(r[9]) !== j[i].v || r[6] !== j[i].phase ||
        Number(r[14]) !== j[i].wheels[0].angle || Number(r[25]) !== j[i].wheels[3].speed) {
      console.error("row " + i + " differs: " + r.join(",")); process.exit(1);
    }
  });
' || fail "trajectory CSV against the JSON"

# --- --no-trajectory and "enabled": false leave it out ---------------------------------------------------------
expect_exit 0 "$Q" plan open.json --no-trajectory --out result.json
js "!('trajectory' in j)"
grep -q 'drives in' out.txt && fail "--no-trajectory still summarises a trajectory"
expect_exit 2 "$Q" plan open.json --no-trajectory --trajectory-csv t.csv
grep -q -- '--trajectory-csv' err.txt || fail "no message for --trajectory-csv with --no-trajectory: $(cat err.txt)"
node -e '
  const s = JSON.parse(require("fs").readFileSync("open.json", "utf8"));
  s.trajectory = {enabled: false};
  require("fs").writeFileSync("off.json", JSON.stringify(s));
  s.trajectory = {v_max: 0.5, sample_period: 0.02, smooth: false};
  require("fs").writeFileSync("slow.json", JSON.stringify(s));
  s.trajectory = {v_max: 100};
  require("fs").writeFileSync("bad.json", JSON.stringify(s));
'
expect_exit 0 "$Q" plan off.json --out result.json
js "!('trajectory' in j)"

# --- options: v_max and the sample period are the scenario's ----------------------------------------------------
expect_exit 0 "$Q" plan slow.json --out result.json
js "j.trajectory.limits.v_max === 0.5 && j.trajectory.sample_period === 0.02" \
   "j.trajectory.samples.every(s => Math.abs(s.v) <= 0.5)" \
   "j.trajectory.segments.every(s => ['not_needed', 'disabled'].includes(s.smoothing))" \
   "j.trajectory.metrics.execution_time === j.trajectory.metrics.raw_execution_time"

# --- bad options: exit 2 with the file and the JSON path --------------------------------------------------------
expect_exit 2 "$Q" plan bad.json
grep -q 'bad.json: trajectory.v_max: must be' err.txt || fail "bad v_max message: $(cat err.txt)"

# --- no path: the trajectory CSV is the header only --------------------------------------------------------------
walled_scenario tiny-walled '{"xy_resolution": 0.2, "theta_bins": 36}' > walled.json
expect_exit 3 "$Q" plan walled.json --out result.json --trajectory-csv none.csv
js "!('trajectory' in j)"
[[ $(wc -l < none.csv) == 1 ]] || fail "a failed plan's trajectory CSV has rows"
echo "trajectory: ok"
