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
