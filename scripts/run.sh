#!/usr/bin/env bash
# The main job: install and build if needed, then evaluate the shipped sidewinding genome.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
./build/snakebot eval genomes/sidewinding.xml "$@"
