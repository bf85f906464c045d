# Shared set-up of the CLI test scripts (sourced, not a test itself): Q = the quadsteer binary (absolute),
# SRC = the source dir, a fresh temp dir as the working directory, and small assertion helpers.
# Usage in a script: source "$(dirname "$0")/common.bash" "$@"
set -euo pipefail
Q="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
SRC="$(cd "${2:-.}" && pwd)"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
cd "$TMP"

fail() { echo "FAIL: $*" >&2; exit 1; }
# expect_exit CODE CMD…: runs CMD, keeps stdout in out.txt and stderr in err.txt, checks the exit code.
expect_exit() {
  local want="$1"; shift
  local got=0
  "$@" >out.txt 2>err.txt || got=$?
  [[ "$got" == "$want" ]] || { cat out.txt err.txt >&2; fail "exit $got, expected $want: $*"; }
}

# js EXPR…: evaluates each EXPR with `j` = the parsed result.json (one node process) and fails unless all are truthy.
js() {
  node -e '
    const j = JSON.parse(require("fs").readFileSync("result.json", "utf8"));
    for (const e of process.argv.slice(1)) if (!eval(e)) { console.error("false: " + e); process.exit(1); }
  ' "$@" || fail "result.json check"
}

# The small scenarios the CLI tests plan, 6 m × 4 m at 0.1 m, written to stdout.
# open_scenario NAME: a free path past one block.
open_scenario() {
  cat <<JSON
{"name": "$1", "map": {"width": 6, "height": 4, "resolution": 0.1,
  "obstacles": [{"type": "rect", "x": 2.8, "y": 0, "w": 0.4, "h": 1.2}]},
 "start": {"x": 1.0, "y": 2.0, "theta": 0}, "goal": {"x": 4.6, "y": 1.2, "theta": 0}}
JSON
}
# walled_scenario NAME PLANNER: the goal in a closed box of walls (valid, free, unreachable); PLANNER is the
# scenario's "planner" object.
walled_scenario() {
  cat <<JSON
{"name": "$1", "map": {"width": 6, "height": 4, "resolution": 0.1,
  "obstacles": [{"type": "rect", "x": 3.4, "y": 1.0, "w": 2.2, "h": 0.2},
                {"type": "rect", "x": 3.4, "y": 2.8, "w": 2.2, "h": 0.2},
                {"type": "rect", "x": 3.4, "y": 1.0, "w": 0.2, "h": 2.0},
                {"type": "rect", "x": 5.4, "y": 1.0, "w": 0.2, "h": 2.0}]},
 "start": {"x": 1.0, "y": 2.0, "theta": 0}, "goal": {"x": 4.5, "y": 2.0, "theta": 0},
 "planner": $2}
JSON
}
