#!/usr/bin/env bash
# quadsteer sweep: the table and JSON, progress on stderr, problems written as valid scenarios, bad usage.
# Usage: sweep.sh QUADSTEER_BINARY SOURCE_DIR
source "$(dirname "$0")/common.bash" "$@"

# What the sweeps below compare ends on the expansion budgets alone: the default 5 s time limit ended problem 3's
# search early under the sanitizers on a loaded machine (1.8 s unloaded there), and its plan differed.
BUDGET='{"time_limit_ms": 10000000}'

# Problems 0–3 of seed 6: one of each kind, planned by the baseline and the multi-modal planner.
expect_exit 0 "$Q" sweep --seed 6 --count 4 --write problems --planner "$BUDGET"
[[ $(grep -c '^sweep [0-9]/4 sweep-6-' err.txt) == 4 ]] || fail "one progress line per problem: $(cat err.txt)"
grep -q '^| 4 | all | 4 | 4 | 0 of 4 |' out.txt || fail "summary row: $(cat out.txt)"
for kind in parking field corridor maze; do
  grep -q "^| 1 | $kind |" out.txt || fail "no row for $kind: $(cat out.txt)"
done
grep -q 'CHECK FAILED' err.txt && fail "a path failed the independent check: $(cat err.txt)"
[[ $(ls problems | wc -l) == 4 ]] || fail "wrote $(ls problems | wc -l) scenario files"
for f in problems/*.json; do
  expect_exit 0 "$Q" check "$f"
  grep -q 'start .*: free' out.txt && grep -q 'goal .*: free' out.txt || fail "$f: start or goal not free: $(cat out.txt)"
done

# The same problems again, as JSON: the same costs (the generator and the planner are deterministic).
expect_exit 0 "$Q" sweep --seed 6 --count 4 --json --planner "$BUDGET"
node -e '
  const j = JSON.parse(require("fs").readFileSync("out.txt", "utf8"));
  const ok = j.seed === 6 && j.problems.length === 4 && j.summary.costlier === 0 && j.summary.failed_checks === 0 &&
    j.problems.every(p => p.multimodal.success && p.baseline.success && p.multimodal.cost <= p.baseline.cost &&
                          p.multimodal.check === "passed" && p.baseline.check === "passed");
  process.exit(ok ? 0 : 1);
' || fail "sweep JSON: $(head -c 600 out.txt)"
first=$(node -e 'const j = JSON.parse(require("fs").readFileSync("out.txt", "utf8")); console.log(j.problems.map(p => p.multimodal.cost).join(","))')
expect_exit 0 "$Q" sweep --seed 6 --count 1 --first 2 --json --planner "$BUDGET"
again=$(node -e 'const j = JSON.parse(require("fs").readFileSync("out.txt", "utf8")); console.log(j.problems[0].index + ":" + j.problems[0].multimodal.cost)')
[[ "$again" == "2:$(echo "$first" | cut -d, -f3)" ]] || fail "problem 2 differs when planned alone: $again vs $first"

# --no-plan writes the same files and plans nothing: byte for byte what a planning sweep with the same options wrote,
# no table.
expect_exit 0 "$Q" sweep --seed 6 --count 4 --write unplanned --no-plan --planner "$BUDGET"
[[ ! -s out.txt ]] || fail "--no-plan printed a table: $(cat out.txt)"
grep -q 'wrote 4 problems into unplanned' err.txt || fail "--no-plan message: $(cat err.txt)"
for f in problems/*.json; do cmp -s "$f" "unplanned/$(basename "$f")" || fail "--no-plan wrote $f differently"; done
expect_exit 2 "$Q" sweep --count 2 --no-plan
grep -q -- '--no-plan' err.txt || fail "--no-plan without --write: $(cat err.txt)"

# --planner sets every problem's planner: stopping at the first path changes the expansions, not the problems.
expansions() { node -e 'const j = JSON.parse(require("fs").readFileSync("out.txt", "utf8")); const m = j.problems[0].multimodal; console.log(m.success ? m.expansions : -1)'; }
expect_exit 0 "$Q" sweep --seed 6 --count 1 --json --planner "$BUDGET"
default_expansions=$(expansions)
expect_exit 0 "$Q" sweep --seed 6 --count 1 --json --planner '{"time_limit_ms": 10000000, "improvement_ratio": 0, "improvement_min_expansions": 0}'
first_path_expansions=$(expansions)
(( first_path_expansions > 0 && first_path_expansions < default_expansions )) ||
  fail "--planner improvement_ratio 0: $first_path_expansions expansions against $default_expansions by default"
expect_exit 2 "$Q" sweep --count 1 --planner '{"improvment_ratio": 1}'
grep -q 'planner.improvment_ratio: unknown key; did you mean "improvement_ratio"' err.txt || fail "--planner typo: $(cat err.txt)"
expect_exit 2 "$Q" sweep --count 1 --planner '{"max_gap": 2}'
grep -q 'planner.max_gap' err.txt || fail "--planner range: $(cat err.txt)"
expect_exit 2 "$Q" sweep --count 1 --planner '[1]'
expect_exit 2 "$Q" sweep --count 1 --planner '{'

# Bad usage: exit 2 with the option named.
expect_exit 2 "$Q" sweep --count 0
grep -q -- '--count' err.txt || fail "bad --count message: $(cat err.txt)"
expect_exit 2 "$Q" sweep --seed -1
grep -q -- '--seed' err.txt || fail "bad --seed message: $(cat err.txt)"
expect_exit 2 "$Q" sweep --count two
expect_exit 0 "$Q" sweep --help
grep -q -- '--reference' out.txt || fail "help lists the options"

echo "sweep.sh: all checks passed"
