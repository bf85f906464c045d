#!/usr/bin/env bash
# Installs everything quadsteer needs on a fresh Debian bookworm machine (run as root).
# Idempotent and fast when all is present: apt is only called for packages that are missing.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

packages=(cmake g++ make libeigen3-dev nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev
          librsvg2-bin)
# pkg-config (Debian's pkgconf): the consumer tests build a program through quadsteer.pc (docs/packaging.md).
packages+=(pkgconf)
# ccache: every build goes through it (scripts/build.sh), so a rebuild or a second clone compiles only what changed.
packages+=(ccache)
# clang-14 and its runtime libraries: the sanitizer build and the libFuzzer targets (scripts/test.sh).
[ "${QUADSTEER_SKIP_SANITIZE:-0}" = 1 ] || packages+=(clang-14 libclang-rt-14-dev)
[ "${QUADSTEER_SKIP_WASM:-0}" = 1 ] || packages+=(emscripten)
[ "${QUADSTEER_SKIP_BROWSER:-0}" = 1 ] || packages+=(chromium)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "bootstrap: installing ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "bootstrap: missing packages (${missing[*]}) and not root; install them with apt-get" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# npm dev-dependencies, only when package.json declares some and they are not installed yet.
if node -e 'const p=require(process.argv[1]);process.exit(Object.keys({...p.dependencies,...p.devDependencies}).length?0:1)' "$here/package.json"; then
  if [ ! -d "$here/node_modules" ] || [ "$here/package-lock.json" -nt "$here/node_modules/.package-lock.json" ]; then
    (cd "$here" && npm ci --no-audit --no-fund)
  fi
fi
