#!/usr/bin/env bash
# Everything `npm test` runs: set-up, build, and every test suite.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/bootstrap.sh
bash scripts/build.sh native
ctest --test-dir build/native --output-on-failure -j"$(nproc 2>/dev/null || echo 2)"
