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
# The overview: every subcommand's name stands apart from its summary, the longest (bench-external) too.
expect_exit 0 "$Q" --help
for sub in check curve plan track bench sweep import bench-external; do
  grep -q "^  $sub  *[A-Z]" out.txt || fail "overview line of $sub: $(grep "^  $sub" out.txt)"
done
grep -q '^  [a-z-]*[a-z][A-Z]' out.txt && fail "the overview runs a name into its summary: $(grep '^  [a-z-]*[a-z][A-Z]' out.txt)"

# A slip in a subcommand's name gets a suggestion, a swap of two letters too; nonsense gets none.
expect_exit 2 "$Q" plna
grep -q "^error: unknown subcommand 'plna'; did you mean \"plan\"?" err.txt || fail "plna: $(head -1 err.txt)"
expect_exit 2 "$Q" help trak
grep -q "^error: unknown subcommand 'trak'; did you mean \"track\"?" err.txt || fail "help trak: $(head -1 err.txt)"
expect_exit 2 "$Q" zzzzzz
grep -q "^error: unknown subcommand 'zzzzzz'$" err.txt || fail "zzzzzz: $(head -1 err.txt)"

# bench-external names every set it accepts, "all" included.
expect_exit 2 "$Q" bench-external tcap
grep -q "unknown benchmark set 'tcap' (tpcap, benchmr, barn, movingai or all)" err.txt || fail "bench-external tcap: $(cat err.txt)"

# check counts in words: "1 obstacle", "2 obstacles".
expect_exit 0 "$Q" check one.json
grep -q ', 1 obstacle$' out.txt || fail "check, one obstacle: $(cat out.txt)"

# plan checks its output paths before it plans: a missing folder is said at once, with nothing planned.
expect_exit 2 "$Q" plan one.json --svg missing-folder/fig.svg
grep -q "folder 'missing-folder' does not exist" err.txt || fail "plan into a missing folder: $(cat err.txt)"
[ -s out.txt ] && fail "plan planned before refusing its output path: $(cat out.txt)"
echo "help: ok"
