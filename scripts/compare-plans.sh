#!/usr/bin/env bash
# Do two builds of the CLI plan bit for bit alike? Plans every scenarios/*.json and the problems of `sweep --seed S
# --count N` (default 1 and 240) with each binary, multi-modal and baseline, with time_limit_ms raised to 1e7 so that
# no result depends on the machine's speed, and compares the result JSON (path, waypoints, costs, expansions,
# searches, trajectory) with every timing field left out. Prints one line per difference and a summary; exit 0 when
# nothing differs, 1 otherwise. How a refactoring is shown to change no plan (issue 24).
# Usage: scripts/compare-plans.sh BIN_BEFORE BIN_AFTER [SEED [COUNT]]
#   e.g. scripts/compare-plans.sh /tmp/old/build/native/quadsteer build/native/quadsteer
set -euo pipefail
[ $# -ge 2 ] && [ -x "$1" ] && [ -x "$2" ] || { echo "usage: scripts/compare-plans.sh BIN_BEFORE BIN_AFTER [SEED [COUNT]]" >&2; exit 2; }
src="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
before="$(realpath "$1")" after="$(realpath "$2")" seed="${3:-1}" count="${4:-240}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# The problems, from the first binary's generator (the second's must write the same files).
mkdir -p "$work/problems-before" "$work/problems-after" "$work/inputs"
"$before" sweep --seed "$seed" --count "$count" --write "$work/problems-before" >/dev/null 2>&1 || true
"$after" sweep --seed "$seed" --count "$count" --write "$work/problems-after" >/dev/null 2>&1 || true
differences=0
if ! diff -rq "$work/problems-before" "$work/problems-after" >/dev/null; then
  echo "compare-plans: the two generators write different problems for seed $seed"
  differences=1
fi

# Every input with no wall-clock limit; a map image named relative to its scenario is made absolute.
node -e '
  const fs = require("fs"), path = require("path");
  const [out, ...files] = process.argv.slice(1);
  for (const f of files) {
    const j = JSON.parse(fs.readFileSync(f, "utf8"));
    j.planner = { ...(j.planner || {}), time_limit_ms: 1e7 };
    if (j.map && typeof j.map.image === "string" && !path.isAbsolute(j.map.image))
      j.map.image = path.resolve(path.dirname(f), j.map.image);
    fs.writeFileSync(path.join(out, path.basename(f)), JSON.stringify(j));
  }' "$work/inputs" "$src"/scenarios/*.json "$work"/problems-before/*.json

# The result without the fields that measure time.
strip='
  const drop = (o) => Array.isArray(o) ? o.map(drop) : o && typeof o === "object"
    ? Object.fromEntries(Object.entries(o).filter(([k]) => !/(^|_)ms$|time_ms|elapsed/.test(k)).map(([k, v]) => [k, drop(v)]))
    : o;
  process.stdout.write(JSON.stringify(drop(JSON.parse(require("fs").readFileSync(process.argv[1], "utf8")))));'
compared=0
for f in "$work"/inputs/*.json; do
  for planner in multi-modal baseline; do
    flag=(); [ "$planner" = baseline ] && flag=(--baseline)
    rm -f "$work/a.json" "$work/b.json"
    "$before" plan "$f" "${flag[@]}" --out "$work/a.json" >/dev/null 2>&1 || true
    "$after" plan "$f" "${flag[@]}" --out "$work/b.json" >/dev/null 2>&1 || true
    node -e "$strip" "$work/a.json" >"$work/a.txt" 2>/dev/null || echo "no result" >"$work/a.txt"
    node -e "$strip" "$work/b.json" >"$work/b.txt" 2>/dev/null || echo "no result" >"$work/b.txt"
    compared=$((compared + 1))
    if ! cmp -s "$work/a.txt" "$work/b.txt"; then
      echo "compare-plans: $(basename "$f" .json) ($planner) differs"
      differences=$((differences + 1))
    fi
  done
done
echo "compare-plans: $compared plans compared ($(ls "$src"/scenarios/*.json | wc -l) scenario files and sweep seed $seed's $count problems, multi-modal and baseline): $differences differ"
[ "$differences" = 0 ]
