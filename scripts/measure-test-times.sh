#!/usr/bin/env bash
# The timings of docs/testing.md, measured the way a developer meets them, each from a clone of this checkout's HEAD
# in a temporary folder (removed at the end), with the machine's load beside each:
#   1. `npm test` from a fresh clone with an empty compiler cache (a machine that never built quadsteer);
#   2. `npm test` from a second fresh clone, with the cache the first one filled (CI after a developer's run);
#   3. `npm test` again in that clone after a one-line change in a core source (search/search.cpp);
#   4. `npm run test:quick` there with nothing changed, and again after another one-line change.
# The user's own ccache and cached header verdicts are left alone: the runs use a cache of their own (CCACHE_DIR,
# XDG_CACHE_HOME in the temporary folder). Takes about half an hour on 2 cores; prints a Markdown table.
# Usage: scripts/measure-test-times.sh [--keep]    (--keep leaves the temporary folder and its logs)
set -euo pipefail
src="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
keep=0
case "${1:-}" in
  "") ;;
  --keep) keep=1 ;;
  *) echo "usage: scripts/measure-test-times.sh [--keep]" >&2; exit 2 ;;
esac
work="$(mktemp -d /tmp/quadsteer-test-times.XXXXXX)"
[ "$keep" = 1 ] || trap 'rm -rf "$work"' EXIT
export CCACHE_DIR="$work/ccache" XDG_CACHE_HOME="$work/cache"
rows=()

# timed LABEL DIR CMD…: runs CMD in DIR, its output in $work/LABEL.log; one table row with the wall time, the
# 1-minute load average before and after, and the last line of the output.
timed() {
  local label="$1" dir="$2"; shift 2
  local log load_before started status=0
  log="$work/$(tr -c 'A-Za-z0-9\n' '-' <<<"$label").log"
  load_before="$(cut -d' ' -f1 /proc/loadavg)"
  started=$SECONDS
  (cd "$dir" && "$@") >"$log" 2>&1 || status=$?
  local s=$((SECONDS - started))
  rows+=("| $label | $((s / 60)):$(printf '%02d' $((s % 60))) | $load_before → $(cut -d' ' -f1 /proc/loadavg) | $([ $status = 0 ] && echo passed || echo "FAILED ($log)") |")
  echo "measure-test-times: $label: ${s} s, exit $status" >&2
}

# one_line_change DIR N: a change of code (not of a comment, which ccache would see through) in a core source.
one_line_change() {
  echo "[[maybe_unused]] static const int kTimingProbe$2 = $2;  // scripts/measure-test-times.sh" \
    >>"$1/core/src/search/search.cpp"
}

git clone -q "$src" "$work/first"
timed "npm test, fresh clone, empty compiler cache" "$work/first" npm test
git clone -q "$src" "$work/second"
timed "npm test, fresh clone, cache of the first clone" "$work/second" npm test
one_line_change "$work/second" 1
timed "npm test again after a one-line change in core/src/search/search.cpp" "$work/second" npm test
timed "npm run test:quick, nothing changed" "$work/second" npm run test:quick
one_line_change "$work/second" 2
timed "npm run test:quick after a one-line change in core/src/search/search.cpp" "$work/second" npm run test:quick

echo "Measured $(date -u +%F) on $(nproc) cores, commit $(git -C "$src" rev-parse --short HEAD):"
echo
echo "| run | wall time | load (1 min) before → after | result |"
echo "|---|---:|---|---|"
printf '%s\n' "${rows[@]}"
