#!/usr/bin/env bash
# Install and build if needed, then run the whole test suite (unit tests, real-simulator tests, CLI tests).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cd build
ctest --output-on-failure -j"$(nproc)" "$@"
