#!/usr/bin/env bash
# quadsteer curve: the --batch line protocol and the per-mode curves (--json, --svg, errors).
# Usage: curve.sh QUADSTEER_BINARY SOURCE_DIR
source "$(dirname "$0")/common.bash" "$@"

# One answer per non-blank line, in order; closed forms: straight 3 m; quarter turn πR/2 (R = 2);
# half circle (0,0,0)→(0,2R,π) = πR (R = 1); identical poses: the empty path '-'.
printf '0 0 0 3 0 0 1\n\n0 0 0 2 2 1.5707963267948966 2\n0 0 0 0 2 3.141592653589793 1\n1 1 1 1 1 1 0.5\n' \
  | "$Q" curve --batch > out.txt
[[ "$(wc -l < out.txt)" == 4 ]] || fail "expected 4 lines, got $(wc -l < out.txt)"
[[ "$(sed -n 1p out.txt)" == "3.000000000 S+" ]] || fail "straight: $(sed -n 1p out.txt)"
[[ "$(sed -n 2p out.txt)" == "3.141592654 L+" ]] || fail "quarter turn: $(sed -n 2p out.txt)"
[[ "$(sed -n 3p out.txt | cut -d' ' -f1)" == "3.141592654" ]] || fail "half circle: $(sed -n 3p out.txt)"
[[ "$(sed -n 4p out.txt)" == "0.000000000 -" ]] || fail "identical poses: $(sed -n 4p out.txt)"

# Malformed lines: reported with their line numbers on stderr, the rest still answered, exit 2 at the end.
rc=0
printf '0 0 0 1 0 0 1\n0 0 zero 1 0 0 1\n0 0 0 1 0 0\n0 0 0 1 0 0 -1\n0 0 0 2 0 0 1\n' \
  | "$Q" curve --batch > out.txt 2> err.txt || rc=$?
[[ "$rc" == 2 ]] || fail "malformed batch exit $rc, expected 2"
[[ "$(wc -l < out.txt)" == 2 ]] || fail "expected the 2 good lines answered, got $(wc -l < out.txt)"
[[ "$(sed -n 2p out.txt)" == "2.000000000 S+" ]] || fail "line after errors: $(sed -n 2p out.txt)"
grep -q '^error: line 2: ' err.txt || fail "no error for line 2: $(cat err.txt)"
grep -q '^error: line 3: ' err.txt || fail "no error for line 3"
grep -q '^error: line 4: R: must be > 0' err.txt || fail "no error for line 4"
[[ "$(wc -l < err.txt)" == 3 ]] || fail "expected 3 error lines"

# Every mode between two poses: JSON with one object per mode; parallel and spin do not exist here.
"$Q" curve --mode all --from 0,0,0 --to 2,-1,0.5 --json > all.json
node -e '
  const a = JSON.parse(require("fs").readFileSync("all.json", "utf8"));
  const by = Object.fromEntries(a.map(c => [c.mode, c]));
  const ok = a.length === 4 && by.ackermann.exists && by.lateral.exists && !by.parallel.exists && !by.spin.exists
    && by.ackermann.length > Math.hypot(2, 1) && by.ackermann.waypoints.length > 10
    && by.ackermann.waypoints.every(w => w.wheels.length === 4)
    && Math.abs(by.ackermann.waypoints.at(-1).x - 2) < 1e-9 && Math.abs(by.ackermann.waypoints.at(-1).y + 1) < 1e-9;
  process.exit(ok ? 0 : 1);' || fail "curve --json content"
# Sideways in lateral: the straight 1.5 m translation to the right, cost = length.
"$Q" curve --mode lateral --from 0,0,0 --to 0,-1.5,0 > lat.txt
grep -q 'length 1.500000 m  cost 1.500000  S+' lat.txt || fail "lateral sideways: $(cat lat.txt)"
# 1.5 m to the left, same heading: the shortest Ackermann word has three cusps and long reverse arcs
# (cost 32.8); the cheapest one drives forward around a loop (17.9) and is longer.
"$Q" curve --mode ackermann --from 0,0,0 --to 0,1.5,0 > short.txt
"$Q" curve --mode ackermann --from 0,0,0 --to 0,1.5,0 --cheapest > cheap.txt
node -e '
  const f = (n) => require("fs").readFileSync(n, "utf8").match(/length ([0-9.]+) m  cost ([0-9.]+)/).slice(1).map(Number);
  const [ls, cs] = f("short.txt"), [lc, cc] = f("cheap.txt");
  process.exit(cc < cs && lc >= ls ? 0 : 1);' || fail "cheapest vs shortest: $(cat short.txt cheap.txt)"
"$Q" curve --mode all --from 0,0,0 --to 3,0.5,0 --svg fig.svg > /dev/null
grep -q '<svg' fig.svg || fail "no SVG written"

# Bad usage: exit 2 with a message naming the option.
rc=0; "$Q" curve --mode sideways --from 0,0,0 --to 1,0,0 2> err.txt || rc=$?
[[ "$rc" == 2 ]] && grep -q -- '--mode: unknown mode' err.txt || fail "unknown mode: rc=$rc $(cat err.txt)"
rc=0; "$Q" curve --mode ackermann --from 0,0 --to 1,0,0 2> err.txt || rc=$?
[[ "$rc" == 2 ]] && grep -q -- '--from' err.txt || fail "bad pose: rc=$rc $(cat err.txt)"
echo "curve CLI: all checks passed"
