#!/usr/bin/env bash
# Installs what is missing (Debian 12 packages; npm packages for the replay page) and builds Snakebot
# into build/. Safe to re-run: it installs nothing that is already there and rebuilds incrementally.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config
  libode-dev libxml2-dev libxml2-utils libtomlplusplus-dev libcli11-dev libfmt-dev libtbb-dev nlohmann-json3-dev
  libnlopt-dev libnlopt-cxx-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  openmpi-bin libopenmpi-dev
  gnuplot-nox chromium
)
# Node.js and npm build the replay page; machines that already have them (from any source) keep theirs.
command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# three.js, esbuild and playwright-core, pinned by web/package-lock.json; skipped when already installed.
if [[ ! -d web/node_modules ]] || ! diff -q web/package-lock.json web/node_modules/.package-lock.json >/dev/null 2>&1; then
  npm ci --prefix web --no-audit --no-fund --loglevel=error
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j"$(nproc)"
