#!/usr/bin/env bash
# quadsteer check: valid scenarios, a start in collision (exit 3), bad input naming file and JSON path (exit 2).
# Usage: check.sh QUADSTEER_BINARY SOURCE_DIR
source "$(dirname "$0")/common.bash" "$@"

"$Q" check "$SRC"/scenarios/*.json > out.txt || fail "a shipped scenario does not check: $(cat out.txt)"
grep -q 'env1-s1' out.txt || fail "env1-s1 missing from the output"
grep -q '400 x 400 cells (20.00 m x 20.00 m at 0.050 m)' out.txt || fail "map size line"
! grep -q 'IN COLLISION' out.txt || fail "a shipped start or goal is in collision"

cat > blocked.json <<'JSON'
{"map": {"width": 6, "height": 4, "obstacles": [{"type": "circle", "x": 1.2, "y": 2.0, "r": 0.3}]},
 "start": {"x": 1.0, "y": 2.0, "theta": 0}, "goal": {"x": 5.0, "y": 2.0, "theta": 0}}
JSON
rc=0; "$Q" check blocked.json > out.txt || rc=$?
[[ "$rc" == 3 ]] || fail "start in collision: exit $rc, expected 3"
grep -q 'start (1.000, 2.000, 0.0000 rad) ackermann: IN COLLISION' out.txt || fail "collision line: $(cat out.txt)"
grep -q 'goal  (5.000, 2.000, 0.0000 rad): free' out.txt || fail "goal line: $(cat out.txt)"
grep -q '120 x 80 cells' out.txt || fail "default resolution 0.05: $(cat out.txt)"

# A goal against a wall: facing the wall (theta 0) its footprint collides, turned a quarter it is free. With
# any heading the planner can end there, so check says free; a position tolerance makes a colliding centre
# reachable too.
cat > wall.json <<'JSON'
{"map": {"width": 6, "height": 4, "obstacles": [{"type": "rect", "x": 5.45, "y": 0, "w": 0.55, "h": 4}]},
 "start": {"x": 1.0, "y": 2.0, "theta": 0}, "goal": {"x": 5.0, "y": 2.0, "theta": 0}}
JSON
rc=0; "$Q" check wall.json > out.txt || rc=$?
[[ "$rc" == 3 ]] && grep -q 'goal  (5.000, 2.000, 0.0000 rad): IN COLLISION' out.txt || fail "goal at the wall: rc=$rc $(cat out.txt)"
sed 's/"theta": 0}}$/"theta": null}}/' wall.json > any.json
rc=0; "$Q" check any.json > out.txt || rc=$?
[[ "$rc" == 0 ]] && grep -q 'goal  (5.000, 2.000, any heading): free' out.txt || fail "any heading: rc=$rc $(cat out.txt)"
sed 's/"theta": 0}}$/"theta": 0, "tolerance": {"xy": 0.5}}}/' wall.json > region.json
rc=0; "$Q" check region.json > out.txt || rc=$?
[[ "$rc" == 0 ]] && grep -q 'a region: a path may still end elsewhere' out.txt || fail "region: rc=$rc $(cat out.txt)"

printf '{"map":{"width":5,"height":5,"resolution":-1,"obstacles":[{"type":"circle","x":1,"y":1,"r":0}]},"start":{"x":1,"y":1,"theta":0},"goal":{"x":4,"y":4,"theta":0}}' > bad.json
rc=0; "$Q" check bad.json 2> err.txt || rc=$?
[[ "$rc" == 2 ]] || fail "bad input: exit $rc, expected 2"
grep -q '^error: bad.json: map.resolution: must be ≥ 0.001 and ≤ 100, got -1' err.txt || fail "resolution message: $(cat err.txt)"
grep -q '^error: bad.json: map.obstacles\[0\].r: ' err.txt || fail "radius message: $(cat err.txt)"
rc=0; "$Q" check missing.json 2> err.txt || rc=$?
[[ "$rc" == 2 ]] && grep -q 'missing.json' err.txt || fail "unreadable file: rc=$rc $(cat err.txt)"
rc=0; "$Q" check 2> /dev/null || rc=$?
[[ "$rc" == 2 ]] || fail "no argument: exit $rc"
"$Q" check --help | grep -q 'usage: quadsteer check' || fail "--help"
"$Q" --help | grep -q 'subcommands:' || fail "top-level --help"
# A goal heading tolerance above 90°: the goal is free if any heading of the interval is, not only its ends. In a
# 0.8 m vertical corridor the robot fits only heading up or down, θ = 0 ± 100° takes in θ = 90°, while its ends
# (±100°) and θ itself collide.
cat > corridor-goal.json <<'JSON'
{"name": "corridor-goal", "map": {"width": 6, "height": 7, "resolution": 0.05, "obstacles": [
   {"type": "rect", "x": 0, "y": 3, "w": 2.6, "h": 4}, {"type": "rect", "x": 3.4, "y": 3, "w": 2.6, "h": 4}]},
 "start": {"x": 3, "y": 1.2, "theta": 1.5707963267948966},
 "goal": {"x": 3, "y": 5, "theta": 0, "tolerance": {"theta_deg": 100}}}
JSON
"$Q" check corridor-goal.json > out.txt || fail "check corridor-goal: exit $?"
grep -q 'goal  (3.000, 5.000, 0.0000 rad): free' out.txt || fail "a tolerance of 100° around θ = 0: $(cat out.txt)"
"$Q" plan corridor-goal.json > out.txt || fail "plan corridor-goal: exit $?"
grep -q '^corridor-goal: success' out.txt || fail "plan corridor-goal: $(cat out.txt)"
sed 's/"theta_deg": 100/"theta_deg": 60/' corridor-goal.json > corridor-60.json  # 0 ± 60° never fits
rc=0; "$Q" plan corridor-60.json > out.txt || rc=$?
[[ "$rc" == 3 ]] && grep -q 'goal_in_collision' out.txt || fail "θ = 0 ± 60° in the corridor: exit $rc, $(cat out.txt)"
# check names a start that sticks out of the map as plan does (out_of_map), not as a collision.
cat > sticks-out.json <<'JSON'
{"name": "sticks-out", "map": {"width": 6, "height": 4, "resolution": 0.1},
 "start": {"x": 0.3, "y": 2, "theta": 0}, "goal": {"x": 4, "y": 2, "theta": 0}}
JSON
rc=0; "$Q" check sticks-out.json > out.txt || rc=$?
[[ "$rc" == 3 ]] && grep -q 'start (0.300, 2.000, 0.0000 rad) ackermann: OUTSIDE THE MAP' out.txt || fail "check sticks-out: exit $rc, $(cat out.txt)"
rc=0; "$Q" plan sticks-out.json > out.txt || rc=$?
[[ "$rc" == 3 ]] && grep -q 'no path (out_of_map)' out.txt || fail "plan sticks-out: exit $rc, $(cat out.txt)"
echo "check CLI: all checks passed"
