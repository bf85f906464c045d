#!/usr/bin/env bash
# quadsteer import and bench-external (docs/benchmarks.md): each set imports to a scenario that `plan` reads and
# solves, bad files and options exit 2 naming the file and the place, and bench-external runs a set and prints its
# table, JSON and figures.
# Usage: import.sh QUADSTEER_BINARY SOURCE_DIR
source "$(dirname "$0")/common.bash" "$@"
DATA="$SRC/benchmarks/external"

# --- every set imports; the scenario reads back and `check` finds start and goal free ------------------------
expect_exit 0 "$Q" import tpcap "$DATA/tpcap/Case4.csv" --out case4.json
grep -q '^tpcap-Case4: 33 obstacles, .* start free, goal free$' err.txt || fail "import summary: $(cat err.txt)"
expect_exit 0 "$Q" check case4.json
expect_exit 0 "$Q" import benchmr "$DATA/benchmr/parking2_1.csv" --out p21.json
expect_exit 0 "$Q" check p21.json
expect_exit 0 "$Q" import barn "$DATA/barn/world_45_cylinders.csv" --out w45.json
expect_exit 0 "$Q" check w45.json
expect_exit 0 "$Q" import movingai "$DATA/movingai/Berlin_0_256.map.scen" --index 3 --out berlin3.json
expect_exit 0 "$Q" check berlin3.json
# Without --out the scenario goes to stdout.
expect_exit 0 "$Q" import barn "$DATA/barn/world_45_cylinders.csv"
cmp -s out.txt w45.json || fail "import to stdout differs from --out"
cp case4.json result.json
js "j.name === 'tpcap-Case4'" "j.robot.length === 4.689" "j.map.obstacles.length === 33" \
   "j.map.obstacles.every(o => o.type === 'polygon')"
cp w45.json result.json
js "j.goal.theta === null" "j.goal.tolerance.xy === 1" "j.start.theta === 1.57"

# --- an imported TPCAP case plans end to end -------------------------------------------------------------------
expect_exit 0 "$Q" plan case4.json --no-trajectory --out result.json
js "j.success === true"

# --- bad input: exit 2, the file and the place named -------------------------------------------------------------
printf '1,2,3,4,5,6,1,3,0,0,1,0,oops,1\r\n' > bad.csv
expect_exit 2 "$Q" import tpcap bad.csv
grep -q '^error: bad.csv: V\[13\]: "oops" is not a finite number$' err.txt || fail "bad vector: $(cat err.txt)"
[[ -s out.txt ]] && fail "a refused import wrote a scenario"
printf '1,2,3,4,5,6,2,3,0,0,1,0,1,1\n' > short.csv
expect_exit 2 "$Q" import tpcap short.csv
grep -q 'V\[9\]' err.txt || fail "short vector: $(cat err.txt)"
expect_exit 2 "$Q" import tpcap "$DATA/tpcap/Case1.csv" --robot benchmark --scale 0.5
grep -q 'scale: --scale applies to --robot quadsteer' err.txt || fail "scale with the benchmark car: $(cat err.txt)"
expect_exit 2 "$Q" import tpcap "$DATA/tpcap/Case1.csv" --robot bicycle
expect_exit 2 "$Q" import parking "$DATA/tpcap/Case1.csv"
grep -q "unknown benchmark set 'parking'" err.txt || fail "unknown set: $(cat err.txt)"
expect_exit 2 "$Q" import movingai "$DATA/movingai/maze-32-32-4-random-1.scen" --index 400
grep -q 'index: must be from 0 to 394, got 400' err.txt || fail "index: $(cat err.txt)"
expect_exit 2 "$Q" import movingai "$DATA/movingai/maze-32-32-4-random-1.scen" --robot benchmark
expect_exit 2 "$Q" import barn "$DATA/barn/world_0_cylinders.csv" --index 1
expect_exit 2 "$Q" import tpcap missing.csv
grep -q '^error: missing.csv: cannot read the TPCAP case' err.txt || fail "missing file: $(cat err.txt)"
mkdir -p grid && printf 'type octile\nheight 2\nwidth 3\nmap\n...\n..\n' > grid/g.map
printf 'version 1\n0\tg.map\t3\t2\t0\t0\t2\t0\t2\n' > grid/g.scen
expect_exit 2 "$Q" import movingai grid/g.scen --scale 0.5
grep -q 'g.map: line 6: has 2 characters, the header says width 3' err.txt || fail "bad grid: $(cat err.txt)"

# --- bench-external: one folder with two TPCAP cases -------------------------------------------------------------
mkdir -p two && cp "$DATA/tpcap/Case4.csv" "$DATA/tpcap/Case12.csv" two/
# On the default budget (200 000 expansions per search, the clock only as a safety net) the result is the same on
# every machine: Case4's baseline spends its expansions.
expect_exit 0 "$Q" bench-external tpcap --dir two --cases --figures figs
grep -q '^| tpcap | benchmark, scale 1 | 2 | 2 | 1/2 |' out.txt || fail "set row: $(cat out.txt)"
grep -qx 'Budget: 200000 expansions per search, and 120000 ms of wall-clock time per plan. Stopped by the time limit (results that depend on this machine'"'"'s speed, "time" in the case table): none.' out.txt \
  || fail "budget line: $(grep Budget out.txt)"
grep -qx 'tpcap failures: Hybrid A\*: Case4 (budget_exhausted: expansions); multi-modal: none' out.txt || fail "failures: $(grep failures out.txt)"
grep -q '^| Case4 | budget_exhausted: expansions | [0-9.]* | – | – | 200000 | expansions | ok |' out.txt || fail "Case4 row: $(grep Case4 out.txt)"
grep -q '^| Case4 |' out.txt && grep -q '^| Case12 |' out.txt || fail "case rows: $(cat out.txt)"
grep -q '^\[1/2\] tpcap Case4: baseline .*, multi-modal ok ' err.txt || fail "progress: $(cat err.txt)"
grep -q '^\[2/2\] tpcap Case12: ' err.txt || fail "progress: $(cat err.txt)"
[[ -s figs/tpcap-Case4.svg && -s figs/tpcap-Case12.svg ]] || fail "figures: $(ls figs)"
grep -q '<svg' figs/tpcap-Case12.svg || fail "figure is not SVG"
expect_exit 0 "$Q" bench-external tpcap --dir two --json --max-expansions 20000
cp out.txt result.json
js "j.time_limit_ms === 120000" "j.max_expansions === 20000" "j.sets.length === 1 && j.sets[0].cases.length === 2" \
   "j.sets[0].cases[0].baseline.reason === 'budget_exhausted' && j.sets[0].cases[0].baseline.stopped_by === 'expansions'" \
   "j.sets[0].cases[0].baseline.expansions === 20000" \
   "j.sets[0].time_limited.length === 0 && j.sets[0].cases.every(c => !c.baseline.time_limited && !c.multimodal.time_limited)" \
   "j.sets[0].cases.every(c => c.multimodal.success && c.multimodal.check === '')" \
   "j.sets[0].multimodal.successes === 2" \
   "j.sets[0].cases.every(c => !c.baseline.success || c.multimodal.cost <= c.baseline.cost + 1e-9)"
# A plan the clock stops is named, and its failure says which budget ran out (1 ms: Case4's baseline needs seconds).
expect_exit 0 "$Q" bench-external tpcap --dir two --time-limit-ms 1 --max-expansions 20000
grep -q '^Budget: 20000 expansions per search, and 1 ms of wall-clock time per plan. Stopped by the time limit (results that depend on this machine'"'"'s speed, "time" in the case table): tpcap Case4 (Hybrid A\*)' out.txt \
  || fail "time-limited plans: $(grep Budget out.txt)"
grep -q '^tpcap failures: Hybrid A\*: Case4 (budget_exhausted: time)' out.txt || fail "time failure: $(grep failures out.txt)"
expect_exit 0 "$Q" bench-external tpcap --dir two --json --time-limit-ms 1 --max-expansions 20000
cp out.txt result.json
js "j.time_limit_ms === 1" "j.sets[0].time_limited[0].case === 'Case4' && j.sets[0].time_limited[0].planner === 'baseline'" \
   "j.sets[0].cases[0].baseline.time_limited === true"
expect_exit 2 "$Q" bench-external tpcap --dir two --time-limit-ms 0
expect_exit 2 "$Q" bench-external all --dir two
expect_exit 2 "$Q" bench-external tpcap --dir grid
grep -q 'holds no tpcap files' err.txt || fail "empty set folder: $(cat err.txt)"
expect_exit 2 "$Q" bench-external tpcap --scale-sweep
# docs/cli.md's example of what import says is what it says.
expect_exit 0 "$Q" import tpcap "$DATA/tpcap/Case4.csv" --out case4.json
said="$(head -1 err.txt | sed 's/; start free, goal free$//')"
grep -qF "e.g. \`$said;" "$SRC/docs/cli.md" || fail "docs/cli.md's import example is not what import says: $said"
echo "import: ok"
