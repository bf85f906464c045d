#!/usr/bin/env bash
# Builds quadsteer. Usage: scripts/build.sh native   (Release build in build/native)
#                          scripts/build.sh cli      (the same tree, only the quadsteer CLI: what npm start needs)
#                          scripts/build.sh wasm     (Release build in build/wasm → web/wasm/quadsteer.{js,wasm},
#                                                     then the npm package in packages/quadsteer/: build-package.mjs)
#                          scripts/build.sh sanitize (clang with ASan + UBSan in build/sanitize: tests and CLI)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
jobs="$(nproc 2>/dev/null || echo 2)"
case "${1:-native}" in
  native)
    cmake -S . -B build/native -DCMAKE_BUILD_TYPE=Release -DQUADSTEER_WARNINGS_AS_ERRORS=ON >/dev/null
    cmake --build build/native -j"$jobs"
    ;;
  cli)
    cmake -S . -B build/native -DCMAKE_BUILD_TYPE=Release -DQUADSTEER_WARNINGS_AS_ERRORS=ON >/dev/null
    cmake --build build/native -j"$jobs" --target quadsteer
    ;;
  wasm)
    # Debian's emscripten finds its JS tools (acorn) only through NODE_PATH; docs/wasm.md.
    export NODE_PATH="${NODE_PATH:+$NODE_PATH:}/usr/share/nodejs"
    emcmake cmake -S . -B build/wasm -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build build/wasm -j"$jobs"
    node scripts/build-package.mjs
    ;;
  sanitize)
    # Debian's clang-14: address and undefined-behaviour sanitizers, the float checks GCC's UBSan lacks, and no
    # recovery, so the first report fails the test that triggered it (docs/hardening.md).
    CC=clang-14 CXX=clang++-14 cmake -S . -B build/sanitize -DCMAKE_BUILD_TYPE=Sanitize -DQUADSTEER_BUILD_BENCH=OFF \
      -DQUADSTEER_WARNINGS_AS_ERRORS=ON \
      -DCMAKE_CXX_FLAGS_SANITIZE="-O1 -fsanitize=address,undefined,float-cast-overflow,float-divide-by-zero -fno-sanitize-recover=all -fno-omit-frame-pointer" \
      -DCMAKE_EXE_LINKER_FLAGS_SANITIZE="-fsanitize=address,undefined" >/dev/null
    cmake --build build/sanitize -j"$jobs"
    ;;
  *) echo "usage: scripts/build.sh native|cli|wasm|sanitize" >&2; exit 2 ;;
esac
