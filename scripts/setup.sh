#!/usr/bin/env bash
# Installs what is missing (Debian 12 packages; npm packages for the replay page) and builds Snakebot.
# Safe to re-run: it installs nothing that is already there and rebuilds incrementally.
#   bash scripts/setup.sh                     the default build, into build/
#   bash scripts/setup.sh --sanitize address  clang, AddressSanitizer + UndefinedBehaviorSanitizer and the
#                                             libFuzzer targets, into build-asan/ (docs/HARDENING.md)
#   bash scripts/setup.sh --sanitize thread   clang, ThreadSanitizer, into build-tsan/
set -euo pipefail
cd "$(dirname "$0")/.."

sanitize=""
if [[ ${1:-} == --sanitize ]]; then
  sanitize=${2:?"--sanitize needs address or thread"}
  [[ $sanitize == address || $sanitize == thread ]] || { echo "setup: --sanitize address|thread, not $sanitize" >&2; exit 2; }
fi

packages=(
  build-essential cmake pkg-config
  libode-dev libxml2-dev libxml2-utils libtomlplusplus-dev libcli11-dev libfmt-dev libtbb-dev nlohmann-json3-dev
  libnlopt-dev libnlopt-cxx-dev
  libboost-dev
  libmujoco-dev libqhull-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  openmpi-bin libopenmpi-dev
  gnuplot-nox chromium python3
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest python3-deap python3-matplotlib
  clang-format
)
# libboost-dev: Boost.Math's exact binomial interval (core/statistics.cpp), header-only.
# python3-dev, pybind11-dev, python3-pybind11: the Python module (python/, docs/PYTHON.md), built for
# /usr/bin/python3; python3-numpy its arrays; python3-pytest its tests; python3-deap and python3-matplotlib
# its examples (examples/).
# clang-format: scripts/format.sh, whose --all --check CI runs (.ci/run).
# libqhull-dev: libmujoco-dev 2.2.2-3's CMake config names /usr/include/libqhull_r but does not depend on it.
# The sanitized builds and the fuzz targets need clang and its runtime libraries (libFuzzer, the sanitizers).
[[ -n $sanitize ]] && packages+=(clang libclang-rt-dev)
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

case $sanitize in
  "")
    cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
    cmake --build build -j"$(nproc)" ;;
  address)
    CXX=clang++ cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSNAKEBOT_SANITIZE=address \
      -DSNAKEBOT_FUZZ=ON -DSNAKEBOT_BENCH=OFF >/dev/null
    cmake --build build-asan -j"$(nproc)" ;;
  thread)
    CXX=clang++ cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSNAKEBOT_SANITIZE=thread \
      -DSNAKEBOT_BENCH=OFF >/dev/null
    cmake --build build-tsan -j"$(nproc)" ;;
esac
