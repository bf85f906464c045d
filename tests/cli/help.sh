#!/usr/bin/env bash
# Help as a newcomer asks for it: `quadsteer help SUBCOMMAND` is that subcommand's --help, optional options are shown
# in brackets, and a long bench reports each scenario as it finishes.
# Usage: help.sh QUADSTEER_BINARY SOURCE_DIR
source "$(dirname "$0")/common.bash" "$@"

for sub in check curve plan track bench sweep import bench-external; do
  expect_exit 0 "$Q" help "$sub"
  cp out.txt help.txt
  expect_exit 0 "$Q" "$sub" --help
  cmp -s out.txt help.txt || fail "quadsteer help $sub differs from quadsteer $sub --help"
  grep -q "^usage: quadsteer $sub" out.txt || fail "help $sub: $(head -1 out.txt)"
done
expect_exit 2 "$Q" help nope
grep -q "unknown subcommand 'nope'" err.txt || fail "help nope: $(cat err.txt)"
expect_exit 0 "$Q" help
grep -q '^subcommands:' out.txt || fail "help: $(cat out.txt)"

# curve's --mode defaults to all: the usage shows it as optional.
expect_exit 0 "$Q" curve --help
grep -q '^usage: .*quadsteer curve --from x,y,th --to x,y,th \[--mode MODE\]' out.txt || fail "curve usage: $(head -1 out.txt)"

# bench: one progress line per scenario on stderr, the table on stdout.
open_scenario one > one.json
open_scenario two > two.json
expect_exit 0 "$Q" bench one.json two.json --repeat 1
grep -q '^\[1/2\] one: Hybrid A\* ok [0-9.]* ms, multi-modal ok [0-9.]* ms$' err.txt || fail "bench progress: $(cat err.txt)"
grep -q '^\[2/2\] two: ' err.txt || fail "bench progress: $(cat err.txt)"
grep -q '^| one |' out.txt || fail "bench table: $(cat out.txt)"
echo "help: ok"
