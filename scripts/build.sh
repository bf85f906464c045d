#!/usr/bin/env bash
# Builds quadsteer. Usage: scripts/build.sh native   (Release build in build/native)
#                          scripts/build.sh cli      (the same tree, only the quadsteer CLI: what npm start needs)
#                          scripts/build.sh wasm     (Release build in build/wasm → web/wasm/quadsteer.{js,wasm},
#                                                     then the npm package in packages/quadsteer/: build-package.mjs)
#                          scripts/build.sh sanitize (clang with ASan + UBSan in build/sanitize: the tests, the CLI,
#                                                     the examples and the libFuzzer targets, one build for both stages)
# With ccache installed (scripts/bootstrap.sh) every compiler call goes through it, so a second clone, or a build
# folder removed and made again, compiles only what changed (docs/testing.md); QUADSTEER_NO_CCACHE=1 turns it off.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
jobs="$(nproc 2>/dev/null || echo 2)"

launcher=()
if [ "${QUADSTEER_NO_CCACHE:-0}" != 1 ] && command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # Paths below the checkout are hashed relative to it, so clones in other folders (CI's) share the cache.
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
else
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=)
fi

# The sanitizers of the sanitize build: address and undefined behaviour, the float checks GCC's UBSan lacks, no
# recovery (the first report fails the test that triggered it), and libFuzzer's coverage instrumentation, so the
# fuzz targets link against the same objects as the tests (docs/hardening.md).
sanitizers="address,undefined,float-cast-overflow,float-divide-by-zero"

case "${1:-native}" in
  native)
    cmake -S . -B build/native -DCMAKE_BUILD_TYPE=Release -DQUADSTEER_WARNINGS_AS_ERRORS=ON "${launcher[@]}" >/dev/null
    cmake --build build/native -j"$jobs"
    ;;
  cli)
    cmake -S . -B build/native -DCMAKE_BUILD_TYPE=Release -DQUADSTEER_WARNINGS_AS_ERRORS=ON "${launcher[@]}" >/dev/null
    cmake --build build/native -j"$jobs" --target quadsteer
    ;;
  wasm)
    # Debian's emscripten finds its JS tools (acorn) only through NODE_PATH; docs/wasm.md.
    export NODE_PATH="${NODE_PATH:+$NODE_PATH:}/usr/share/nodejs"
    emcmake cmake -S . -B build/wasm -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
    cmake --build build/wasm -j"$jobs"
    node scripts/build-package.mjs
    ;;
  sanitize)
    CC=clang-14 CXX=clang++-14 cmake -S . -B build/sanitize -DCMAKE_BUILD_TYPE=Sanitize -DQUADSTEER_BUILD_BENCH=OFF \
      -DQUADSTEER_WARNINGS_AS_ERRORS=ON -DQUADSTEER_BUILD_FUZZERS=ON "${launcher[@]}" \
      -DCMAKE_CXX_FLAGS_SANITIZE="-O2 -fsanitize=fuzzer-no-link,$sanitizers -fno-sanitize-recover=all -fno-omit-frame-pointer" \
      -DCMAKE_EXE_LINKER_FLAGS_SANITIZE="-fsanitize=address,undefined" >/dev/null
    cmake --build build/sanitize -j"$jobs"
    ;;
  *) echo "usage: scripts/build.sh native|cli|wasm|sanitize" >&2; exit 2 ;;
esac
