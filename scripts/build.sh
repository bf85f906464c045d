#!/usr/bin/env bash
# Builds quadsteer. Usage: scripts/build.sh native   (Release build in build/native)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
jobs="$(nproc 2>/dev/null || echo 2)"
case "${1:-native}" in
  native)
    cmake -S . -B build/native -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build build/native -j"$jobs"
    ;;
  *) echo "usage: scripts/build.sh native" >&2; exit 2 ;;
esac
