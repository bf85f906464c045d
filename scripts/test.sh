#!/usr/bin/env bash
# Everything `npm test` runs: set-up, build, and every test suite.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/bootstrap.sh
bash scripts/build.sh native
ctest --test-dir build/native --output-on-failure -j"$(nproc 2>/dev/null || echo 2)"

# The same unit and CLI tests built with clang's address and undefined-behaviour sanitizers; any report aborts
# the test that triggered it. Then each fuzzer replays its kept inputs and runs for a short fixed time
# (docs/hardening.md; `npm run fuzz -- SECONDS` runs them longer). QUADSTEER_SKIP_SANITIZE=1 skips both.
if [ "${QUADSTEER_SKIP_SANITIZE:-0}" = 1 ]; then
  echo "test: QUADSTEER_SKIP_SANITIZE=1, skipping the sanitizer and fuzzer stages"
else
  bash scripts/build.sh sanitize
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir build/sanitize --output-on-failure -j"$(nproc 2>/dev/null || echo 2)"
  bash scripts/fuzz.sh "${QUADSTEER_FUZZ_SECONDS:-15}"
fi

# The WebAssembly module and its JS API: built after the native CLI, whose results the Node tests compare
# against (they run build/native/quadsteer themselves, in this run). QUADSTEER_SKIP_WASM=1 skips this part, as
# it skips installing emscripten in scripts/bootstrap.sh.
if [ "${QUADSTEER_SKIP_WASM:-0}" = 1 ]; then
  echo "test: QUADSTEER_SKIP_WASM=1, skipping the WebAssembly build and tests/node"
else
  bash scripts/build.sh wasm
  node --test tests/node/
fi

# The browser demo end to end (tests/e2e/, docs/web.md): the presets generated into web/scenarios/, then
# Debian's Chromium driven by playwright-core against scripts/serve.mjs. Needs the WebAssembly build above;
# QUADSTEER_SKIP_BROWSER=1 skips it, as it skips installing chromium in scripts/bootstrap.sh.
if [ "${QUADSTEER_SKIP_WASM:-0}" = 1 ] || [ "${QUADSTEER_SKIP_BROWSER:-0}" = 1 ]; then
  echo "test: skipping the browser tests (tests/e2e) with QUADSTEER_SKIP_WASM or QUADSTEER_SKIP_BROWSER"
else
  node scripts/build-web.mjs
  node --test tests/e2e/
fi
