#!/usr/bin/env bash
# The main job (`npm start`): set up, build the native CLI and the WebAssembly module, check every scenario,
# generate the demo's presets and serve the browser demo (web/) on http://127.0.0.1:8080 (PORT/HOST override).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/bootstrap.sh
bash scripts/build.sh native
for f in scenarios/*.json; do
  build/native/quadsteer check "$f" || echo "start: $f: check exited $? (the demo is served anyway)" >&2
done
bash scripts/build.sh wasm
node scripts/build-web.mjs
exec node scripts/serve.mjs --port "${PORT:-8080}" --host "${HOST:-127.0.0.1}"
