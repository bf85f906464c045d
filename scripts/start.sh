#!/usr/bin/env bash
# The main job (`npm start`): set up, build the WebAssembly module and the page, and serve the browser demo (web/)
# on http://127.0.0.1:8080 (PORT/HOST override). The port is checked first, before any build. The native CLI is
# built after the page is served, in the background at the lowest priority (the demo does not need it; `npm test`
# builds it with the tests and benchmarks): a fresh clone serves the page after one build, not two.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/phases.bash
port="${PORT:-8080}" host="${HOST:-127.0.0.1}"

phase "port check"
if ! node scripts/serve.mjs --check --port "$port" --host "$host"; then
  echo "start: port $port on $host is in use (another server, or an earlier npm start?). Free it, or pick another: PORT=$((port + 1)) npm start" >&2
  exit 2
fi

phase "setup"
bash scripts/bootstrap.sh

phase "module build (WebAssembly)"
bash scripts/build.sh wasm

phase "page build"
node scripts/build-web.mjs

# The CLI, then a check of every scenario with it; one line says how it went. Its log: build/cli-build.log.
build_cli_in_background() {
  mkdir -p build
  if ! nice -n 19 bash scripts/build.sh cli >build/cli-build.log 2>&1; then
    echo "start: the CLI did not build (the demo is unaffected); see build/cli-build.log" >&2
    return 1
  fi
  local f failed=0
  for f in scenarios/*.json; do
    build/native/quadsteer check "$f" >>build/cli-build.log 2>&1 || { echo "start: $f: quadsteer check exited $?" >&2; failed=1; }
  done
  [[ $failed == 0 ]] && echo "start: the CLI is built (build/native/quadsteer), and every scenario checks"
  return 0
}

phase "serving (Ctrl+C stops); the CLI builds in the background (build/cli-build.log)"
# In a session of its own (setsid, util-linux: always there on Debian), so that Ctrl+C, which stops the server,
# also stops an unfinished build: its whole process group is killed on the way out.
export -f build_cli_in_background
setsid bash -c build_cli_in_background &
cli_build=$!
trap 'kill -- -$cli_build 2>/dev/null || true' EXIT
node scripts/serve.mjs --port "$port" --host "$host"
