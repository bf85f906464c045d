#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang's address and undefined-behaviour sanitizers (build/fuzz) and
# runs each for SECONDS (default 60), after replaying every input kept in fuzz/regressions/. Any crash, sanitizer
# report or broken invariant fails the run and leaves the input in fuzz/regressions/TARGET/ (commit it: it is
# replayed from then on, by `npm test` too). docs/hardening.md.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET ...]      e.g. npm run fuzz -- 600
# QUADSTEER_FUZZ_BUILT=DIR runs the targets already built in DIR (npm test: build/sanitize, whose objects carry the
# fuzzer instrumentation too) instead of building them in the working folder.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
seconds="${1:-60}"
[[ "$seconds" =~ ^[0-9]+$ ]] || { echo "usage: scripts/fuzz.sh [SECONDS] [TARGET ...]" >&2; exit 2; }
shift || true
targets=("$@")
out="${QUADSTEER_FUZZ_DIR:-build/fuzz}"  # build and working folder (a second one lets two runs go side by side)
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_scenario_reader fuzz_plan fuzz_curves)

bin_dir="${QUADSTEER_FUZZ_BUILT:-}"
if [ -z "$bin_dir" ]; then
  # Only the fuzz targets and the libraries they link, optimised for executions per second.
  bin_dir="$out"
  sanitizers="address,undefined,float-cast-overflow,float-divide-by-zero"
  launcher=()
  command -v ccache >/dev/null && [ "${QUADSTEER_NO_CCACHE:-0}" != 1 ] && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  CC=clang-14 CXX=clang++-14 cmake -S . -B "$out" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DQUADSTEER_BUILD_FUZZERS=ON \
    -DQUADSTEER_BUILD_CLI=OFF -DQUADSTEER_BUILD_TESTS=OFF -DQUADSTEER_BUILD_BENCH=OFF -DQUADSTEER_BUILD_EXAMPLES=OFF \
    -DQUADSTEER_INSTALL=OFF "${launcher[@]}" \
    -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,$sanitizers -fno-sanitize-recover=all -fno-omit-frame-pointer" >/dev/null
  cmake --build "$out" -j"$(nproc 2>/dev/null || echo 2)" -- --no-print-directory >/dev/null
fi

# Seed corpora from the repository's own inputs (the reader's first byte picks JSON, YAML or PGM).
seeds="$out/seeds"
rm -rf "$seeds" && mkdir -p "$seeds"/{fuzz_scenario_reader,fuzz_plan,fuzz_curves}
for f in scenarios/*.json tests/bad-input/*.json; do
  [ -f "$f" ] || continue
  name="$(basename "$f" .json)"
  { printf '\0'; cat "$f"; } > "$seeds/fuzz_scenario_reader/json-$name"
  cp "$f" "$seeds/fuzz_plan/$name"
done
for f in scenarios/maps/*.yaml tests/data/*.yaml tests/bad-input/*.yaml; do
  [ -f "$f" ] && { printf '\1'; cat "$f"; } > "$seeds/fuzz_scenario_reader/yaml-$(basename "$f")"
done
for f in scenarios/maps/*.pgm tests/data/*.pgm tests/bad-input/*.pgm; do
  [ -f "$f" ] && { printf '\2'; head -c 4096 "$f"; } > "$seeds/fuzz_scenario_reader/pgm-$(basename "$f")"
done
# The benchmark formats (docs/benchmarks.md): one small file of each.
ext=benchmarks/external
for f in "$ext"/tpcap/Case1.csv "$ext"/tpcap/Case13.csv "$ext"/benchmr/parking1_0.csv; do
  { printf '\3'; cat "$f"; } > "$seeds/fuzz_scenario_reader/vector-$(basename "$f")"
done
{ printf '\4'; head -c 2048 "$ext"/barn/world_0_cylinders.csv; } > "$seeds/fuzz_scenario_reader/cylinders"
{ printf '\4'; cat "$ext"/benchmr/robot_car.csv; } > "$seeds/fuzz_scenario_reader/outline"
{ printf '\5'; cat "$ext"/movingai/maze-32-32-4.map; } > "$seeds/fuzz_scenario_reader/grid-map"
{ printf '\6'; head -c 2048 "$ext"/movingai/maze-32-32-4-random-1.scen; } > "$seeds/fuzz_scenario_reader/grid-scen"
node -e '
  const fs = require("fs");
  const poses = [[1, 0.62, 30, 360, 1, 0, 0, 0, 3, 1, 1.5, 0.2], [0.68, 0.52, 85, 1, 0.01, -2, 5, 3, 2, -1, -3, 3.1],
                 [50, 0.02, 1, 3600, 30, 0, 0, 0, 0, 0, 1e-9, 0], [1, 1, 45, 90, 1, 1e6, -1e6, 7, -1e6, 1e6, -7, 0]];
  poses.forEach((p, i) => fs.writeFileSync(`'"$seeds"'/fuzz_curves/seed-${i}`, Buffer.from(new Float64Array(p).buffer)));'

# fuzz_target T: replays T's kept inputs, then fuzzes it for SECONDS; its report on stdout, its failure on stderr.
fuzz_target() {
  local t="$1" bin="$bin_dir/$1" kept="fuzz/regressions/$1" corpus="$out/corpus/$1" started status=0
  mkdir -p "$kept" "$corpus"
  if compgen -G "$kept/*" >/dev/null; then
    echo "fuzz: $t: replaying $(ls "$kept" | wc -l) kept inputs"
    "$bin" -runs=1 "$kept"/* >"$out/$t.replay.log" 2>&1 || { tail -40 "$out/$t.replay.log" >&2; return 1; }
  fi
  echo "fuzz: $t for ${seconds} s"
  started=$(date +%s)
  if ! "$bin" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=3072 -max_len=16384 -print_final_stats=1 \
       -artifact_prefix="$kept/" "$corpus" "$seeds/$t" >"$out/$t.log" 2>&1; then
    tail -60 "$out/$t.log" >&2
    echo "fuzz: $t FOUND A PROBLEM; the input is in $kept/ (commit it once fixed)" >&2
    status=1
  fi
  grep -E '^stat::(number_of_executed_units|average_exec_per_sec)' "$out/$t.log" | tr '\n' ' ' || true
  echo
  # What ran, not what was asked: a run that finds a problem stops early.
  printf '%s %s %s s %s executions\n' "$(date -u +%FT%TZ)" "$t" "$(( $(date +%s) - started ))" \
    "$(grep -E '^stat::number_of_executed_units' "$out/$t.log" | awk '{print $2}')" >> "$out/history.log"
  return $status
}

# The targets fuzz side by side (they are independent; on 2 cores three runs of 15 s take 15 s, not 45), and their
# reports are printed in order once all have ended.
for t in "${targets[@]}"; do
  [ -x "$bin_dir/$t" ] || { echo "fuzz: no target $t" >&2; exit 2; }
done
pids=()
for t in "${targets[@]}"; do
  fuzz_target "$t" >"$out/$t.report" 2>&1 &
  pids+=($!)
done
status=0
for i in "${!targets[@]}"; do
  wait "${pids[$i]}" || status=1
  cat "$out/${targets[$i]}.report"
done
exit $status
