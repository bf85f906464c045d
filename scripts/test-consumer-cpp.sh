#!/usr/bin/env bash
# Uses quadsteer the way another C++ project would (docs/packaging.md): builds the two libraries alone (Release,
# build/consumer/lib) — or, given a build folder (`scripts/test-consumer-cpp.sh build/native`, as npm test does
# right after building it), uses that one — installs them with `cmake --install` into a temporary prefix, and then
#   - compiles every installed header on its own against that prefix, and checks that each internal one is there
#     only because another installed header includes it and that docs/packaging.md lists every one;
#   - checks quadsteerConfigVersion.cmake's compatibility rule;
#   - builds and runs tests/consumer/cpp/main.cpp through find_package(quadsteer), through pkg-config, and with
#     add_subdirectory() of this repository (tests/consumer/cpp/add_subdirectory/, build/consumer/subdirectory).
# One line per check; a failed step's output is shown. Exit 0 only when every check passed. The build folders under
# build/consumer/ are kept, so a second run only rebuilds what changed. Used by scripts/test.sh (npm test).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
root="$PWD"
jobs="$(nproc 2>/dev/null || echo 2)"
out=build/consumer
mkdir -p "$out"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# The prefix is made anew at each run, in a fixed place below the checkout, so the consumers' compiler calls are the
# same from run to run (and from clone to clone, for ccache).
prefix="$root/$out/prefix"
rm -rf "$prefix"
consumer=tests/consumer/cpp
failed=0
started=$SECONDS

# Compiler calls go through ccache when it is there, as in scripts/build.sh: the add_subdirectory() build compiles
# quadsteer's sources with the flags of build/native, in a folder as deep (build/consumer-quadsteer), so its objects
# come from the cache that build/native filled.
launcher=()
if [ "${QUADSTEER_NO_CCACHE:-0}" != 1 ] && command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=1
fi
# The header check's verdicts, by the digest of everything it depends on: kept beside the build and in the user's
# cache, so a fresh clone of unchanged headers on the same machine does not compile them again.
verdicts="${XDG_CACHE_HOME:-$HOME/.cache}/quadsteer/header-checks"

ok() { printf 'consumer-cpp: ok    %s\n' "$*"; }
bad() { printf 'consumer-cpp: FAIL  %s\n' "$*"; failed=1; }
# step LOG CMD…: runs CMD with its output in LOG; on failure shows the end of LOG and returns 1.
step() {
  local log="$1"; shift
  if "$@" >"$log" 2>&1; then return 0; fi
  tail -40 "$log" | sed 's/^/    /'
  return 1
}

# --- the library, built and installed --------------------------------------------------------------------------
t=$SECONDS
built="${1:-}"
if [ -n "$built" ] && [ ! -f "$built/CMakeCache.txt" ]; then
  echo "consumer-cpp: $built is not a configured build folder" >&2
  exit 2
fi
build_library() {
  step "$out/lib.log" cmake -S . -B "$out/lib" -DCMAKE_BUILD_TYPE=Release -DQUADSTEER_WARNINGS_AS_ERRORS=ON \
    -DQUADSTEER_BUILD_TESTS=OFF -DQUADSTEER_BUILD_BENCH=OFF -DQUADSTEER_BUILD_CLI=OFF -DQUADSTEER_BUILD_EXAMPLES=OFF &&
    step "$out/lib-build.log" cmake --build "$out/lib" -j"$jobs"
}
if { [ -n "$built" ] || build_library; } &&
   step "$out/install.log" cmake --install "${built:-$out/lib}" --prefix "$prefix"; then
  ok "library built and installed: $(find "$prefix" -type f | wc -l) files, $(find "$prefix/include" -name '*.hpp' | wc -l) headers ($((SECONDS - t)) s)"
else
  bad "library build or install (logs: $out/lib*.log, $out/install.log)"
  exit 1
fi
export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
[ -f "$prefix/lib/pkgconfig/quadsteer.pc" ] || PKG_CONFIG_PATH="$(dirname "$(find "$prefix" -name quadsteer.pc | head -1)")"

# --- the installed headers -------------------------------------------------------------------------------------
# Each compiles on its own, as the first include of a file, with warnings as errors. The result is kept with a
# digest of everything it depends on (the headers, the compiler, Eigen's and nlohmann_json's versions, this
# script), so an unchanged set is not compiled again: about 40 compiler runs, the slowest part of a warm run.
# A deprecated 0.3 path (core/deprecated/) is one #include of a header of a part folder and nothing else
# (scripts/check-layers.mjs): it compiles when that header does, so it is checked for being exactly that instead.
t=$SECONDS
cflags="$(pkg-config --cflags quadsteer)"
headers=$(cd "$prefix/include" && find quadsteer -name '*.hpp' | sort)
forwarding=() compiled=()
for h in $headers; do
  if head -1 "$prefix/include/$h" | grep -q '^// Deprecated header'; then forwarding+=("$h"); else compiled+=("$h"); fi
done
bad_forward=()
for h in "${forwarding[@]}"; do
  target="$(sed -nE 's/^#include "(quadsteer\/[a-z_]+\/[a-z_]+\.hpp)"$/\1/p' "$prefix/include/$h")"
  { [ -n "$target" ] && [[ " ${compiled[*]} " == *" $target "* ]] &&
    [ "$(grep -cvE '^(//.*|#pragma once|#include .*|)$' "$prefix/include/$h")" = 0 ]; } || bad_forward+=("$h")
done
if [ ${#bad_forward[@]} -eq 0 ]; then
  ok "the ${#forwarding[@]} deprecated 0.3 paths each forward to one installed header"
else
  bad "deprecated headers that do not just forward to an installed header: ${bad_forward[*]}"
fi
headers="${compiled[*]}"
digest="$( (cd "$prefix/include" && cat $headers; g++ --version; pkg-config --modversion eigen3 nlohmann_json;
            cat "$root/scripts/test-consumer-cpp.sh") | sha256sum | cut -c1-64)"
if [ "$(cat "$out/headers.ok" 2>/dev/null)" = "$digest" ] || [ -f "$verdicts/$digest" ]; then
  ok "every installed header compiles on its own ($(wc -w <<<"$headers") headers, unchanged since the last check)"
elif printf '%s\n' $headers | CFLAGS_Q="$cflags" xargs -P"$jobs" -I{} sh -c \
     'printf "#include <%s>\n" "$1" | g++ -std=c++17 -Wall -Wextra -Werror -fsyntax-only $CFLAGS_Q -x c++ - \
        >/dev/null 2>&1 || { echo "    $1 does not compile on its own:"; printf "#include <%s>\n" "$1" |
        g++ -std=c++17 -Wall -Wextra -Werror -fsyntax-only $CFLAGS_Q -x c++ - 2>&1 | head -20; exit 1; }' _ {} \
     >"$out/headers.log" 2>&1; then
  echo "$digest" >"$out/headers.ok"
  mkdir -p "$verdicts" 2>/dev/null && touch "$verdicts/$digest" 2>/dev/null || true
  ok "every installed header compiles on its own ($(wc -w <<<"$headers") headers, $((SECONDS - t)) s)"
else
  rm -f "$out/headers.ok"
  cat "$out/headers.log"
  bad "installed headers compile on their own"
fi
# Nothing is installed that is not needed: an internal header (its first line says so) is there only because
# another installed header includes it; every installed header is listed in docs/packaging.md.
extra=() unlisted=()
for h in $headers; do
  if head -1 "$prefix/include/$h" | grep -q '^// Internal header'; then
    grep -rqsE "^[[:space:]]*#[[:space:]]*include[[:space:]]*[\"<]$h[\">]" "$prefix/include" || extra+=("$h")
    head -1 "$prefix/include/$h" | grep -q 'installed because a public header includes it' || extra+=("$h")
  fi
  grep -qF "\`$h\`" docs/packaging.md || unlisted+=("$h")
done
if [ ${#extra[@]} -eq 0 ] && [ ${#unlisted[@]} -eq 0 ]; then
  ok "no installed header is unneeded, docs/packaging.md lists each one"
else
  [ ${#extra[@]} -eq 0 ] || bad "installed although no installed header includes it, or marked not installed: ${extra[*]}"
  [ ${#unlisted[@]} -eq 0 ] || bad "installed but not listed in docs/packaging.md: ${unlisted[*]}"
fi

# --- quadsteerConfigVersion.cmake: which requests it accepts ----------------------------------------------------
major=$(sed -nE 's/^#define QUADSTEER_VERSION_MAJOR ([0-9]+)/\1/p' "$prefix/include/quadsteer/version.hpp")
minor=$(sed -nE 's/^#define QUADSTEER_VERSION_MINOR ([0-9]+)/\1/p' "$prefix/include/quadsteer/version.hpp")
patch=$(sed -nE 's/^#define QUADSTEER_VERSION_PATCH ([0-9]+)/\1/p' "$prefix/include/quadsteer/version.hpp")
version_file="$(find "$prefix" -name quadsteerConfigVersion.cmake | head -1)"
# accepts REQUEST: whether find_package(quadsteer REQUEST) would take this package.
accepts() {
  local v="$1" parts
  IFS=. read -ra parts <<<"$v"
  cat >"$work/version-check.cmake" <<EOF
set(PACKAGE_FIND_VERSION "$v")
set(PACKAGE_FIND_VERSION_MAJOR "${parts[0]:-0}")
set(PACKAGE_FIND_VERSION_MINOR "${parts[1]:-0}")
set(PACKAGE_FIND_VERSION_PATCH "${parts[2]:-0}")
set(PACKAGE_FIND_VERSION_COUNT ${#parts[@]})
set(CMAKE_SIZEOF_VOID_P 8)
include("$version_file")
if(NOT PACKAGE_VERSION_COMPATIBLE)
  message(FATAL_ERROR "no")
endif()
EOF
  cmake -P "$work/version-check.cmake" >/dev/null 2>&1
}
if [ "$major" -eq 0 ]; then
  yes=("0.$minor" "0.$minor.0") no=("0.$((minor + 1))" "1.0")
  [ "$patch" -eq 0 ] || yes+=("0.$minor.$patch")
  [ "$minor" -eq 0 ] || no+=("0.$((minor - 1))")
  rule="0.$minor.x only"
else
  yes=("$major" "$major.0" "$major.$minor") no=("$((major + 1)).0" "$major.$((minor + 1))" "$((major - 1)).0")
  rule="$major.x from $major.$minor"
fi
wrong=()
for v in "${yes[@]}"; do accepts "$v" || wrong+=("refuses $v"); done
for v in "${no[@]}"; do ! accepts "$v" || wrong+=("accepts $v"); done
if [ ${#wrong[@]} -eq 0 ]; then
  ok "quadsteerConfigVersion.cmake $major.$minor.$patch accepts ${yes[*]}, refuses ${no[*]} ($rule)"
else
  bad "quadsteerConfigVersion.cmake $major.$minor.$patch: ${wrong[*]}"
fi

# --- the consumer program, three ways ---------------------------------------------------------------------------
# run_consumer HOW BINARY: runs it; its last line says what it checked.
run_consumer() {
  local how="$1" bin="$2" line
  if line="$("$bin" 2>&1)"; then
    ok "$how: ${line#consumer: }"
  else
    bad "$how: ${line#consumer: }"
  fi
}

t=$SECONDS
if step "$out/find-package.log" cmake -S "$consumer" -B "$work/find-package" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" \
       -DCMAKE_PREFIX_PATH="$prefix" &&
   step "$out/find-package-build.log" cmake --build "$work/find-package"; then
  run_consumer "find_package(quadsteer) ($((SECONDS - t)) s)" "$work/find-package/consumer"
else
  bad "find_package(quadsteer): the consumer does not build (log: $out/find-package*.log)"
fi

t=$SECONDS
cxx=(g++)
[ ${#launcher[@]} -eq 0 ] || cxx=(ccache g++)
# shellcheck disable=SC2046  # pkg-config's output is a list of flags
if step "$out/pkg-config.log" "${cxx[@]}" -std=c++17 -O2 -c "$consumer/main.cpp" $(pkg-config --cflags quadsteer) \
       -o "$work/main.o" &&
   step "$out/pkg-config.log" "${cxx[@]}" -std=c++17 -O2 -c "$consumer/old_paths.cpp" $(pkg-config --cflags quadsteer) \
       -o "$work/old_paths.o" &&
   step "$out/pkg-config.log" g++ "$work/main.o" "$work/old_paths.o" $(pkg-config --libs quadsteer) \
       -o "$work/consumer-pkg-config"; then
  run_consumer "pkg-config quadsteer $(pkg-config --modversion quadsteer) ($((SECONDS - t)) s)" "$work/consumer-pkg-config"
else
  bad "pkg-config: the consumer does not build (log: $out/pkg-config.log)"
fi

t=$SECONDS
if step "$out/subdirectory.log" cmake -S "$consumer/add_subdirectory" -B "$out/subdirectory" -DCMAKE_BUILD_TYPE=Release \
       -DQUADSTEER_WARNINGS_AS_ERRORS=ON "${launcher[@]}" -DQUADSTEER_SUBPROJECT_BINARY_DIR="$root/build/consumer-quadsteer" &&
   step "$out/subdirectory-build.log" cmake --build "$out/subdirectory" -j"$jobs" &&
   step "$out/subdirectory-install.log" cmake --install "$out/subdirectory" --prefix "$work/subdirectory-prefix"; then
  if [ -n "$(find "$work/subdirectory-prefix" -type f 2>/dev/null)" ]; then
    bad "add_subdirectory: quadsteer installed files without QUADSTEER_INSTALL=ON"
  fi
  run_consumer "add_subdirectory: only quadsteer_core, quadsteer_io, nothing installed ($((SECONDS - t)) s)" \
    "$out/subdirectory/consumer"
else
  bad "add_subdirectory: the consumer does not configure or build (logs: $out/subdirectory*.log)"
fi

if [ "$failed" -ne 0 ]; then
  echo "consumer-cpp: FAILED ($((SECONDS - started)) s)"
  exit 1
fi
echo "consumer-cpp: every check passed ($((SECONDS - started)) s)"
