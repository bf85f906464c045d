#!/usr/bin/env bash
# The main job (`npm start`): set up, build, and check every scenario.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/bootstrap.sh
bash scripts/build.sh native
status=0
for f in scenarios/*.json; do
  build/native/quadsteer check "$f" || status=$?
done
exit "$status"
