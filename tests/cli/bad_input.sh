#!/usr/bin/env bash
# quadsteer plan on the bad-input catalogue (tests/bad-input/expected.tsv): each malformed or hostile scenario exits
# with its expected code, within the timeout, and its stderr has the expected message naming the file; bad input is
# never an "internal error". All failures are listed, then the script fails.
# Usage: bad_input.sh QUADSTEER_BINARY SOURCE_DIR
source "$(dirname "$0")/common.bash" "$@"

# The catalogue's map.image paths are relative to the scenario files and the messages name the files as given, so
# run from the repository (the temporary folder of common.bash keeps each case's stdout and stderr).
OUT="$TMP"
cd "$SRC"
DIR=tests/bad-input
[[ -f "$DIR/expected.tsv" ]] || fail "$DIR/expected.tsv not found"

failures=()
declare -A listed=()
cases=0
line_no=0
while IFS= read -r line || [[ -n "$line" ]]; do
  line_no=$((line_no + 1))
  [[ -z "$line" || "$line" == \#* ]] && continue
  IFS=$'\t' read -r file want message <<<"$line"
  if [[ -z "$file" || ! "$want" =~ ^[0-9]+$ ]]; then
    failures+=("expected.tsv line $line_no: not FILE<TAB>EXIT<TAB>MESSAGE: $line")
    continue
  fi
  if [[ -n "${listed[$file]:-}" ]]; then
    failures+=("expected.tsv line $line_no: $file listed twice")
    continue
  fi
  listed[$file]=1
  cases=$((cases + 1))
  path="$DIR/$file"
  if [[ ! -f "$path" ]]; then
    failures+=("$file: listed in expected.tsv but missing")
    continue
  fi

  got=0
  start=$(date +%s%N)
  timeout 30 "$Q" plan "$path" >"$OUT/out.txt" 2>"$OUT/err.txt" || got=$?
  ms=$((($(date +%s%N) - start) / 1000000))
  # One line of the output for the report (stderr may hold raw bytes from the file, e.g. invalid UTF-8).
  shown=$(head -c 400 "$OUT/err.txt" | tr -d '\000' | head -3 | tr '\n' '|')
  [[ -n "$shown" ]] || shown=$(head -c 200 "$OUT/out.txt" | head -1)

  if [[ "$got" == 124 ]]; then
    failures+=("$file: timed out after 30 s (expected exit $want)")
    continue
  fi
  if [[ "$got" != "$want" ]]; then
    failures+=("$file: exit $got, expected $want (${ms} ms): $shown")
    continue
  fi
  if [[ -n "$message" ]] && ! grep -aqF -- "$message" "$OUT/err.txt"; then
    failures+=("$file: stderr lacks \"$message\": $shown")
  fi
  if [[ "$want" == 2 ]]; then
    if grep -aqi 'internal error' "$OUT/err.txt"; then
      failures+=("$file: bad input reported as an internal error: $shown")
    fi
    # Every error names the scenario or the YAML/PGM it reads (all of them inside tests/bad-input/).
    if ! grep -aq '^error: ' "$OUT/err.txt"; then
      failures+=("$file: no \"error: \" line on stderr: $shown")
    fi
    if grep -a '^error: ' "$OUT/err.txt" | grep -avqF -- "error: $DIR/"; then
      failures+=("$file: an error line does not name the file: $(grep -a '^error: ' "$OUT/err.txt" | grep -avF -- "error: $DIR/" | head -1)")
    fi
    if [[ -s "$OUT/out.txt" ]]; then
      failures+=("$file: bad input but stdout is not empty: $(head -c 200 "$OUT/out.txt")")
    fi
  fi
  # A hang guard, not a timing test: 5 s, or for a case that sets its own planner.time_limit_ms, that limit honoured
  # (1.5 × it + 1 s: a loaded machine under the sanitizers still returns within it).
  bound=5000
  own="$(grep -ao '"time_limit_ms": *[0-9.]*' "$DIR/$file" | head -1 | grep -ao '[0-9.]*$' || true)"
  if [[ -n "$own" ]]; then
    bound=$(awk -v t="$own" -v b="$bound" 'BEGIN { v = 1.5 * t + 1000; print (v > b ? int(v) : b) }')
  fi
  if ((ms > bound)); then
    failures+=("$file: took $ms ms (more than $bound ms)")
  fi
done <"$DIR/expected.tsv"

# No silent gaps: every scenario file of the folder is a case.
for path in "$DIR"/*.json; do
  file="${path#"$DIR"/}"
  [[ -n "${listed[$file]:-}" ]] || failures+=("$file: not listed in expected.tsv")
done
((cases >= 60)) || failures+=("only $cases cases in expected.tsv (at least 60 expected)")

if ((${#failures[@]})); then
  printf 'FAIL: %s\n' "${failures[@]}" >&2
  fail "${#failures[@]} of the bad-input checks failed ($cases cases)"
fi
echo "bad input: all $cases cases passed"
