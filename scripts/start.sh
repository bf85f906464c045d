#!/usr/bin/env bash
# The main job (`npm start`): set up, build the native CLI and the WebAssembly module (only what the demo needs:
# `npm test` builds the tests and benchmarks), check every scenario, generate the demo's presets and serve the
# browser demo (web/) on http://127.0.0.1:8080 (PORT/HOST override). The port is checked first, before any build.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/phases.bash
port="${PORT:-8080}" host="${HOST:-127.0.0.1}"

phase "port check"
if ! node scripts/serve.mjs --check --port "$port" --host "$host"; then
  echo "start: port $port on $host is in use (another server, or an earlier npm start?). Free it, or pick another: PORT=8081 npm start" >&2
  exit 2
fi

phase "setup"
bash scripts/bootstrap.sh

phase "native build (the CLI)"
bash scripts/build.sh cli
for f in scenarios/*.json; do
  build/native/quadsteer check "$f" >/dev/null || echo "start: $f: check exited $? (the demo is served anyway)" >&2
done

phase "module build (WebAssembly)"
bash scripts/build.sh wasm

phase "page build"
node scripts/build-web.mjs

phase "serving (Ctrl+C stops)"
exec node scripts/serve.mjs --port "$port" --host "$host"
