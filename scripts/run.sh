#!/usr/bin/env bash
# The main job: install and build if needed, then evolve a gait with the seed's defaults (Table 1).
# Arguments are passed on to `snakebot evolve`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
./build/snakebot evolve --preset sidewinding "$@"
