#!/usr/bin/env bash
# Builds quadsteer. Usage: scripts/build.sh native   (Release build in build/native)
#                          scripts/build.sh wasm     (Release build in build/wasm → web/wasm/quadsteer.{js,wasm})
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
jobs="$(nproc 2>/dev/null || echo 2)"
case "${1:-native}" in
  native)
    cmake -S . -B build/native -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build build/native -j"$jobs"
    ;;
  wasm)
    # Debian's emscripten finds its JS tools (acorn) only through NODE_PATH; docs/wasm.md.
    export NODE_PATH="${NODE_PATH:+$NODE_PATH:}/usr/share/nodejs"
    emcmake cmake -S . -B build/wasm -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build build/wasm -j"$jobs"
    ;;
  *) echo "usage: scripts/build.sh native|wasm" >&2; exit 2 ;;
esac
