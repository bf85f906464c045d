#!/usr/bin/env bash
# Compares the planner of this working tree with the CLI built from an earlier commit, side by side on one CPU:
# both run `quadsteer bench` on the same scenario files in alternating rounds (old first in odd rounds, new first
# in even ones), and scripts/bench-compare.mjs prints per-scenario medians over the rounds, cost and expansions,
# the ratios, and for random problems the median and p90 over the problems (docs/planner.md, "Speed").
#
#   scripts/bench-vs-release.sh REV [--rounds N] [--cpu C] [--sweep SEED:COUNT]… [--json] [INPUT…]
#
# REV      a commit or tag (0.1.0 is 9c3239e, 0.3.0 is 334c2a8); its CLI is built once into build/release/<sha>
# --rounds how many alternating rounds (default 5); each is one `bench --repeat 1` per binary
# --cpu    the CPU both run on (default 1; taskset)
# --sweep  also the random problems SEED:COUNT of `quadsteer sweep` (written by this tree's generator)
# --json   print the comparison as JSON instead of Markdown
# INPUT    scenario files or folders (default: the six paper scenarios, scenarios/env*.json)
set -euo pipefail
cd "$(dirname "$0")/.."

usage() { sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
[[ $# -ge 1 ]] || usage
rev="$1"; shift
rounds=5 cpu=1 json=""
sweeps=() inputs=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --rounds) rounds="$2"; shift 2 ;;
    --cpu) cpu="$2"; shift 2 ;;
    --sweep) sweeps+=("$2"); shift 2 ;;
    --json) json="--json"; shift ;;
    -h|--help) usage ;;
    *) inputs+=("$1"); shift ;;
  esac
done
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || { echo "--rounds: a positive integer, not '$rounds'" >&2; exit 2; }
sha=$(git rev-parse --verify --quiet "$rev^{commit}") || { echo "bench-vs-release: no commit '$rev'" >&2; exit 2; }

old_dir="build/release/$sha"
old_bin="$old_dir/quadsteer"
if [[ ! -x "$old_bin" ]]; then
  echo "building the CLI of $rev ($sha) into $old_dir" >&2
  rm -rf "$old_dir/src"
  mkdir -p "$old_dir"
  git worktree add --detach --force "$old_dir/src" "$sha" >/dev/null
  launcher=()
  command -v ccache >/dev/null && [[ -z "${QUADSTEER_NO_CCACHE:-}" ]] && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  cmake -S "$old_dir/src" -B "$old_dir/build" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
  cmake --build "$old_dir/build" -j"$(nproc)" --target quadsteer >/dev/null
  cp "$(find "$old_dir/build" -maxdepth 2 -name quadsteer -type f -perm -u+x | head -1)" "$old_bin"
  git worktree remove --force "$old_dir/src"
  rm -rf "$old_dir/build"
fi
bash scripts/build.sh cli >/dev/null
new_bin=build/native/quadsteer

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sets=()
[[ ${#inputs[@]} -gt 0 ]] || inputs=(scenarios/env*.json)
mkdir -p "$work/given"
for i in "${inputs[@]}"; do
  if [[ -d "$i" ]]; then cp "$i"/*.json "$work/given/"
  elif [[ -f "$i" ]]; then cp "$i" "$work/given/"
  else echo "bench-vs-release: no file or folder '$i'" >&2; exit 2
  fi
done
sets+=("given")
for s in "${sweeps[@]}"; do
  seed="${s%%:*}" count="${s##*:}"
  "$new_bin" sweep --seed "$seed" --count "$count" --write "$work/sweep-$seed" --no-plan 2>/dev/null
  sets+=("sweep-$seed")
done

pin=()
command -v taskset >/dev/null && pin=(taskset -c "$cpu")
for set in "${sets[@]}"; do
  for ((r = 1; r <= rounds; ++r)); do
    order=(old new)
    (( r % 2 == 0 )) && order=(new old)
    for which in "${order[@]}"; do
      bin=$old_bin
      [[ $which == new ]] && bin=$new_bin
      echo "round $r/$rounds of $set: $which" >&2
      "${pin[@]}" "$bin" bench "$work/$set" --repeat 1 --json >"$work/$set.$which.$r.json" || true
    done
  done
done
node scripts/bench-compare.mjs $json --rev "$rev" --work "$work" --rounds "$rounds" "${sets[@]}"
