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
