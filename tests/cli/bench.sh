#!/usr/bin/env bash
# quadsteer bench: a Markdown row per scenario, the JSON form, argument errors.
# Usage: bench.sh QUADSTEER_BINARY SOURCE_DIR
source "$(dirname "$0")/common.bash" "$@"

mkdir set
open_scenario bench-open > set/a-open.json
walled_scenario bench-walled '{"xy_resolution": 0.2, "theta_bins": 36, "mode_selection": "all"}' > set/b-walled.json
echo "not a scenario" > set/notes.txt  # ignored: only *.json files are read from a directory

# --- Markdown table: header, rule, one row per scenario ------------------------------------------
expect_exit 0 "$Q" bench set --repeat 1
head -1 out.txt | grep -q '^| Scenario | Hybrid A\* length \[m\] | cost |' || fail "header: $(head -1 out.txt)"
head -1 out.txt | grep -q 'Multi-modal length \[m\] | cost | switches | reversals | expansions | median ms' || fail "header columns"
sed -n 2p out.txt | grep -q '^| :--- | ---: |' || fail "rule: $(sed -n 2p out.txt)"
[[ $(grep -c '^| bench-' out.txt) == 2 ]] || fail "expected 2 scenario rows: $(cat out.txt)"
columns=$(head -1 out.txt | awk -F'|' '{print NF}')
while IFS= read -r row; do
  [[ $(awk -F'|' '{print NF}' <<<"$row") == "$columns" ]] || fail "row has a different column count: $row"
done < <(grep '^| bench-' out.txt)
grep '^| bench-open |' out.txt | grep -q '| [0-9]*\.[0-9][0-9] |' || fail "open row has no lengths"
grep '^| bench-walled |' out.txt | grep -Eq '\| (no_path|budget_exhausted) \|' || fail "walled row shows no reason"
# Execution times: the baseline's and the multi-modal planner's exec, raw exec and back-end columns, the others' exec.
head -1 out.txt | grep -q '| median ms | exec \[s\] | raw exec \[s\] | back-end | Multi-modal length' || fail "baseline exec columns"
head -1 out.txt | grep -q '| expansions | median ms | exec \[s\] | raw exec \[s\] | back-end | all: length' || fail "multi-modal exec columns"
head -1 out.txt | grep -q 'all: median ms | all: exec \[s\] | heuristic:' || fail "all: exec column"
head -1 out.txt | grep -q 'heuristic: median ms | heuristic: exec \[s\] |$' || fail "heuristic: exec column"
# bench-open: cells 7-9 (baseline) and 16-18 (multi-modal): seconds, seconds, "X ms = Y %"; smoothed no slower than raw.
open_row=$(grep '^| bench-open |' out.txt)
for first in 7 16; do  # awk field N = cell N (the first holds "| Scenario")
  awk -F' [|] ' -v f="$first" '{
    exec = $f; raw = $(f + 1); back = $(f + 2)
    if (exec !~ /^[0-9]+\.[0-9][0-9]$/ || raw !~ /^[0-9]+\.[0-9][0-9]$/ || exec + 0 <= 0 || exec + 0 > raw + 0) exit 1
    if (back !~ /^[0-9.]+ ms = [0-9]+\.[0-9] %$/) exit 1
  }' <<<"$open_row" || fail "bench-open exec cells from field $first: $open_row"
done
# The walled problem has no path, so no trajectory: "–" in every exec cell of the baseline.
awk -F' [|] ' '{ if ($7 != "–" || $8 != "–" || $9 != "–") exit 1 }' <<<"$(grep '^| bench-walled |' out.txt)" ||
  fail "walled row exec cells: $(grep '^| bench-walled |' out.txt)"

# Files named one by one, in the order given.
expect_exit 0 "$Q" bench set/b-walled.json set/a-open.json --repeat 1
[[ $(grep '^| bench-' out.txt | head -1 | cut -d'|' -f2) == " bench-walled " ]] || fail "file order"

# --- JSON ------------------------------------------------------------------------------------------
expect_exit 0 "$Q" bench set --repeat 2 --json
node -e '
  const j = JSON.parse(require("fs").readFileSync("out.txt", "utf8"));
  const ok = j.repeat === 2 && j.scenarios.length === 2 &&
    j.scenarios.every(s => ["baseline", "multimodal", "mode_selection_all", "mode_selection_heuristic"].every(k =>
      ["success", "reason", "length", "cost", "switches", "reversals", "expansions", "median_ms"].every(f => f in s[k]) &&
      s[k].times_ms.length === 2)) &&
    j.scenarios[0].scenario === "bench-open" && j.scenarios[0].multimodal.success === true &&
    j.scenarios[1].baseline.success === false &&
    JSON.stringify(j.scenarios[0].modes) === JSON.stringify(["ackermann", "lateral", "parallel"]);
  if (!ok) { console.error(JSON.stringify(j, null, 1)); process.exit(1); }
' || fail "bench --json content"
# The trajectory keys: with a path, positive execution times, smoothed ≤ raw, the back-end timed as often as the plan
# and its share a finite positive fraction; without one, null (and no back-end times).
node -e '
  const j = JSON.parse(require("fs").readFileSync("out.txt", "utf8"));
  const problems = [];
  let timed = 0;
  for (const s of j.scenarios)
    for (const k of ["baseline", "multimodal", "mode_selection_all", "mode_selection_heuristic"]) {
      const r = s[k], at = s.scenario + "." + k;
      if (!["execution_time", "raw_execution_time", "smoothed_segments", "backend_median_ms", "backend_times_ms",
            "backend_share"].every(f => f in r)) problems.push(at + ": missing keys");
      else if (r.success) {
        ++timed;
        if (!(r.execution_time > 0 && r.raw_execution_time > 0)) problems.push(at + ": execution times not positive");
        if (!(r.execution_time <= r.raw_execution_time + 1e-9)) problems.push(at + ": smoothed slower than raw");
        if (!(Number.isInteger(r.smoothed_segments) && r.smoothed_segments >= 0)) problems.push(at + ": smoothed_segments");
        if (!(r.backend_times_ms.length === j.repeat && r.backend_times_ms.every(t => t > 0))) problems.push(at + ": backend_times_ms");
        const t = [...r.backend_times_ms].sort((a, b) => a - b), n = t.length;
        const median = n % 2 ? t[(n - 1) / 2] : (t[n / 2 - 1] + t[n / 2]) / 2;
        if (Math.abs(r.backend_median_ms - median) > 1e-12) problems.push(at + ": backend_median_ms is not the median");
        if (!(typeof r.backend_share === "number" && Number.isFinite(r.backend_share) && r.backend_share > 0 &&
              Math.abs(r.backend_share - r.backend_median_ms / r.median_ms) < 1e-12)) problems.push(at + ": backend_share");
      } else if (![r.execution_time, r.raw_execution_time, r.smoothed_segments, r.backend_median_ms, r.backend_share]
                     .every(v => v === null) || r.backend_times_ms.length !== 0) problems.push(at + ": failed plan with trajectory values");
    }
  if (timed < 4) problems.push("only " + timed + " runs with a path");
  if (problems.length) { console.error(problems.join("\n")); process.exit(1); }
' || fail "bench --json execution times"

# A scenario that turns the back-end off has a path but no trajectory: "–" in the table, null in the JSON.
open_scenario bench-off | node -e '
  const s = JSON.parse(require("fs").readFileSync(0, "utf8"));
  s.trajectory = {enabled: false};
  console.log(JSON.stringify(s));' > off.json
expect_exit 0 "$Q" bench off.json --repeat 1
awk -F' [|] ' '{ if ($2 !~ /^[0-9]+\.[0-9][0-9]$/ || $7 != "–" || $8 != "–" || $9 != "–" || $16 != "–") exit 1 }' \
  <<<"$(grep '^| bench-off |' out.txt)" || fail "trajectory off row: $(grep '^| bench-off |' out.txt)"
expect_exit 0 "$Q" bench off.json --repeat 1 --json
node -e '
  const r = JSON.parse(require("fs").readFileSync("out.txt", "utf8")).scenarios[0].multimodal;
  if (!(r.success === true && r.execution_time === null && r.backend_share === null)) { console.error(r); process.exit(1); }
' || fail "trajectory off JSON"

# --- bad input -------------------------------------------------------------------------------------
expect_exit 2 "$Q" bench set --repeat 0
grep -q -- '--repeat' err.txt || fail "--repeat 0 message: $(cat err.txt)"
expect_exit 2 "$Q" bench set --repeat many
expect_exit 2 "$Q" bench no-such-dir
mkdir empty
expect_exit 2 "$Q" bench empty
echo '{"name": 1}' > bad.json
expect_exit 2 "$Q" bench bad.json set
# Default directory: scenarios/ under the working directory.
expect_exit 2 "$Q" bench
mkdir scenarios && cp set/a-open.json scenarios/
expect_exit 0 "$Q" bench --repeat 1
[[ $(grep -c '^| bench-open |' out.txt) == 1 ]] || fail "default scenarios/ directory"


# --repeat is bounded as the module's benchmarkPlan is: a typo must not start a bench that never ends.
expect_exit 2 "$Q" bench "$SRC/scenarios/env2-s2.json" --repeat 1000000000
grep -q -- '--repeat: must be from 1 to 100000, got 1000000000' err.txt || fail "repeat bound: $(cat err.txt)"
expect_exit 2 "$Q" bench "$SRC/scenarios/env2-s2.json" --repeat 0

echo "bench.sh: all checks passed"
