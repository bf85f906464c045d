#!/usr/bin/env bash
# Everything `npm test` runs: set-up, build, and every test suite, each under a phase header with its elapsed
# time; a suite's per-test lines are kept in build/test-logs/ and shown only for what failed; one summary at the
# end with each suite's pass/fail counts and the names of what failed. Exit 0 only when every suite passed.
# QUADSTEER_SKIP_SANITIZE=1, QUADSTEER_SKIP_WASM=1, QUADSTEER_SKIP_BROWSER=1 skip those stages (docs/hardening.md,
# docs/wasm.md, docs/web.md). `scripts/test.sh quick` (`npm run test:quick`, the edit-test loop) runs the native
# and the Node suites only: no consumer projects, sanitizers, fuzzers or browser (docs/testing.md).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/phases.bash
jobs="$(nproc 2>/dev/null || echo 2)"
logs=build/test-logs
mkdir -p "$logs"
case "${1:-all}" in
  all) quick=0 ;;
  quick) quick=1 ;;
  *) echo "usage: scripts/test.sh [quick]" >&2; exit 2 ;;
esac

summary=()   # one line per suite
failed=0

# ctest_suite NAME BUILD_DIR [ENV…]: runs one ctest tree quietly; on failure shows the failed tests' output.
ctest_suite() {
  local name="$1" dir="$2" log="$logs/$1.log"; shift 2
  local status=0
  env "$@" ctest --test-dir "$dir" -j"$jobs" --output-on-failure >"$log" 2>&1 || status=$?
  local counts
  counts="$(grep -E '^[0-9]+% tests passed' "$log" | tail -1 || true)"
  local total passed
  total="$(sed -nE 's/.* out of ([0-9]+).*/\1/p' <<<"$counts")"
  local nfail
  nfail="$(sed -nE 's/.*, ([0-9]+) tests failed.*/\1/p' <<<"$counts")"
  total="${total:-0}" nfail="${nfail:-0}"
  passed=$((total - nfail))
  if [ "$status" -ne 0 ]; then
    failed=1
    local names
    names="$(sed -nE 's/^[[:space:]]*[0-9]+ - (.*) \((Failed|Timeout|SEGFAULT|Subprocess aborted|Exception|Not Run)\).*/\1/p' "$log" | paste -sd, - || true)"
    echo "$name: FAILED — output of the failed tests:"
    # Each failed test's line and the output ctest printed for it (up to the next test's lines).
    awk '/^ *[0-9]+\/[0-9]+ Test +#[0-9]+: .*\*\*\*/ {show=1; print; next}
         /^ *Start +[0-9]+: |^ *[0-9]+\/[0-9]+ Test +#[0-9]+: / {show=0}
         show' "$log" | head -400
    sed -n '/The following tests FAILED/,$p' "$log"
    summary+=("$(printf '%-22s %4d passed, %3d failed: %s' "$name" "$passed" "$nfail" "${names:-see $log}")")
  else
    echo "$name: $passed tests passed (log: $log)"
    summary+=("$(printf '%-22s %4d passed' "$name" "$passed")")
  fi
}

# node_suite NAME DIR [CONCURRENCY]: node --test with its TAP output kept; on failure shows the failing tests. The
# test files run CONCURRENCY at a time (default: node's own, one fewer than the cores).
node_suite() {
  local name="$1" dir="$2" log="$logs/$1.log" concurrency=()
  [ -z "${3:-}" ] || concurrency=(--test-concurrency="$3")
  local status=0
  node --test "${concurrency[@]}" --test-reporter=tap "$dir" >"$log" 2>&1 || status=$?
  local pass fail
  pass="$(sed -nE 's/^# pass ([0-9]+)/\1/p' "$log" | tail -1)"
  fail="$(sed -nE 's/^# fail ([0-9]+)/\1/p' "$log" | tail -1)"
  pass="${pass:-0}" fail="${fail:-0}"
  if [ "$status" -ne 0 ]; then
    failed=1
    local names
    names="$(sed -nE 's/^ *not ok [0-9]+ - (.*)$/\1/p' "$log" | grep -v '^tests/\|\.mjs$' | paste -sd, - || true)"
    echo "$name: FAILED — the failing tests:"
    awk '/^ *not ok /{show=1} show{print} /^ *\.\.\.$/{show=0}' "$log" | head -300
    summary+=("$(printf '%-22s %4d passed, %3d failed: %s' "$name" "$pass" "$fail" "${names:-see $log}")")
  else
    echo "$name: $pass tests passed (log: $log)"
    summary+=("$(printf '%-22s %4d passed' "$name" "$pass")")
  fi
}

phase "setup"
bash scripts/bootstrap.sh

phase "native build (library, CLI, tests, benchmarks)"
bash scripts/build.sh native

phase "native tests (unit and CLI)"
ctest_suite "native" build/native

if [ "$quick" = 1 ]; then
  phase "module build (WebAssembly)"
  bash scripts/build.sh wasm
  phase "module tests (Node)"
  node_suite "node" tests/node/ "$jobs"
  phase "summary"
  printf '%s\n' "${summary[@]}"
  if [ "$failed" -ne 0 ]; then
    echo "npm run test:quick: FAILED (logs in $logs/)"
    exit 1
  fi
  echo "npm run test:quick: the native and Node suites passed in $(elapsed_total) (npm test runs every suite)"
  exit 0
fi

# quadsteer as a library another C++ project builds on (docs/packaging.md): installed and used through
# find_package, pkg-config and add_subdirectory, each check one line in the log.
phase "consumer tests (C++: find_package, pkg-config, add_subdirectory)"
consumer_log="$logs/consumer-cpp.log"
consumer_status=0
bash scripts/test-consumer-cpp.sh build/native >"$consumer_log" 2>&1 || consumer_status=$?
consumer_ok="$(grep -c '^consumer-cpp: ok ' "$consumer_log" || true)"
if [ "$consumer_status" -eq 0 ]; then
  echo "consumer-cpp: $consumer_ok checks passed (log: $consumer_log)"
  summary+=("$(printf '%-22s %4d passed' "consumer-cpp" "$consumer_ok")")
else
  failed=1
  echo "consumer-cpp: FAILED:"
  cat "$consumer_log"
  summary+=("$(printf '%-22s %4d passed, %3d failed: %s' "consumer-cpp" "$consumer_ok" \
    "$(grep -c '^consumer-cpp: FAIL ' "$consumer_log" || true)" \
    "$(sed -nE 's/^consumer-cpp: FAIL +//p' "$consumer_log" | cut -c1-60 | paste -sd, -)")")
fi

# The same unit and CLI tests built with clang's address and undefined-behaviour sanitizers; any report aborts
# the test that triggered it. Then each fuzzer replays its kept inputs and runs for a short fixed time
# (docs/hardening.md; `npm run fuzz -- SECONDS` runs them longer).
if [ "${QUADSTEER_SKIP_SANITIZE:-0}" = 1 ]; then
  echo "test: QUADSTEER_SKIP_SANITIZE=1, skipping the sanitizer and fuzzer stages"
  summary+=("$(printf '%-22s skipped (QUADSTEER_SKIP_SANITIZE=1)' "sanitizers, fuzzers")")
else
  phase "sanitizer build (ASan + UBSan: tests, CLI, examples and fuzz targets)"
  bash scripts/build.sh sanitize
  phase "sanitizer tests"
  ctest_suite "sanitizers" build/sanitize ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1
  phase "fuzzers (${QUADSTEER_FUZZ_SECONDS:-15} s each)"
  if QUADSTEER_FUZZ_BUILT=build/sanitize bash scripts/fuzz.sh "${QUADSTEER_FUZZ_SECONDS:-15}" >"$logs/fuzz.log" 2>&1; then
    echo "fuzzers: no finding (log: $logs/fuzz.log)"
    summary+=("$(printf '%-22s %4d targets without a finding' "fuzzers" "$(grep -c '^fuzz: .* for ' "$logs/fuzz.log")")")
  else
    failed=1
    cat "$logs/fuzz.log"
    summary+=("$(printf '%-22s FAILED: %s' "fuzzers" "$(grep -E 'FINDING|crash|error' "$logs/fuzz.log" | head -3 | paste -sd' ' -)")")
  fi
fi

# The WebAssembly module and its JS API: built after the native CLI, whose results the Node tests compare
# against. QUADSTEER_SKIP_WASM=1 skips this part, as it skips installing emscripten in scripts/bootstrap.sh.
if [ "${QUADSTEER_SKIP_WASM:-0}" = 1 ]; then
  echo "test: QUADSTEER_SKIP_WASM=1, skipping the WebAssembly build and tests/node"
  summary+=("$(printf '%-22s skipped (QUADSTEER_SKIP_WASM=1)' "node, browser")")
else
  phase "module build (WebAssembly)"
  bash scripts/build.sh wasm
  phase "module tests (Node)"
  node_suite "node" tests/node/ "$jobs"

  # The browser demo end to end (tests/e2e/, docs/web.md): the presets generated into web/scenarios/, then
  # Debian's Chromium driven by playwright-core against scripts/serve.mjs.
  if [ "${QUADSTEER_SKIP_BROWSER:-0}" = 1 ]; then
    echo "test: QUADSTEER_SKIP_BROWSER=1, skipping the browser tests (tests/e2e)"
    summary+=("$(printf '%-22s skipped (QUADSTEER_SKIP_BROWSER=1)' "browser")")
  else
    phase "page build and browser tests (Chromium)"
    node scripts/build-web.mjs
    node_suite "browser" tests/e2e/ "$jobs"
  fi
fi

phase "summary"
printf '%s\n' "${summary[@]}"
if [ "$failed" -ne 0 ]; then
  echo "npm test: FAILED (logs in $logs/)"
  exit 1
fi
echo "npm test: every suite passed in $(elapsed_total)"
