#!/usr/bin/env bash
# The include rule (scripts/check-layers.mjs, docs/architecture.md "Rooms"): the tree keeps it, and each way of
# breaking it is caught with the file, the line and the reason: an include up, one sideways, a deprecated 0.3 path,
# a file outside the part folders, an unknown folder, I/O in the core.
# Usage: layers.sh QUADSTEER_BINARY SOURCE_DIR (the binary is not used)
source "$(dirname "$0")/common.bash" "$@"
check="$SRC/scripts/check-layers.mjs"

expect_exit 0 node "$check" --root "$SRC"
grep -q 'keep the include rule' out.txt || fail "no verdict: $(cat out.txt err.txt)"

# broken EXPECTED_LINE EDIT…: in a fresh copy of the tree, EDIT (a shell command run in the copy) makes the check
# fail (exit 1) with EXPECTED_LINE among its messages.
broken() {
  local want="$1"; shift
  rm -rf tree && mkdir tree && cp -r "$SRC/core" "$SRC/tools" tree/
  (cd tree && eval "$*")
  expect_exit 1 node "$check" --root tree
  grep -qF -- "$want" err.txt || fail "expected \"$want\" after: $*; got: $(cat err.txt)"
}
geometry=core/include/quadsteer/kinematics/geometry.hpp
broken "$geometry:6: kinematics may not include quadsteer/search/heuristic.hpp (search is above kinematics)" \
  "sed -i '6i #include \"quadsteer/search/heuristic.hpp\"' $geometry"
broken "core/src/trajectory/smoother.cpp:1: trajectory may not include quadsteer/search/search.hpp (search is beside trajectory, not below it)" \
  "sed -i '1i #include \"quadsteer/search/search.hpp\"' core/src/trajectory/smoother.cpp"
broken "core/src/world/world.cpp:1: world may not include quadsteer/plan/planner.hpp (plan is above world)" \
  "sed -i '1i #include \"quadsteer/plan/planner.hpp\"' core/src/world/world.cpp"
broken "core/src/plan/planner.cpp:1: plan may not include quadsteer/io/svg.hpp (io is above plan)" \
  "sed -i '1i #include \"quadsteer/io/svg.hpp\"' core/src/plan/planner.cpp"
broken "core/src/io/svg.cpp:1: io may not include quadsteer/tools/benchmark.hpp (tools is above io)" \
  "sed -i '1i #include \"quadsteer/tools/benchmark.hpp\"' core/src/io/svg.cpp"
broken "tools/src/benchmark.cpp:1: quadsteer/planner.hpp is a deprecated 0.3 path" \
  "sed -i '1i #include \"quadsteer/planner.hpp\"' tools/src/benchmark.cpp"
broken "core/src/path/path.cpp:1: path includes <nlohmann/json.hpp>: only io and the tools may" \
  "sed -i '1i #include <nlohmann/json.hpp>' core/src/path/path.cpp"
broken "core/src/loose.cpp: a file outside the part folders" "touch core/src/loose.cpp"
broken "core/include/quadsteer/misc: folder \"misc\" is not a part" "mkdir core/include/quadsteer/misc"
broken "core/deprecated/quadsteer/robot.hpp: a deprecated header must only forward" \
  "echo 'inline int extra() { return 1; }' >> core/deprecated/quadsteer/robot.hpp"
echo "layers: ok"
