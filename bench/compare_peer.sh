#!/usr/bin/env bash
# Snakebot against the peer a user would write instead (DEAP + PyODE, ../shared/peers/deap_pyode_snake.py):
# both score one random generation of the same size at the same physics (segment mass 1 = density 29.84,
# SUBSTEPS physics sub-steps per control step, servo gain 20), one after the other, and the rates and their
# ratio are printed.
#
#   bash bench/compare_peer.sh [POPULATION] [THREADS] [SUBSTEPS]
#
# Defaults 40, 2 and 5 (Snakebot's physics.substeps; 10 was the default the speed issue was stated at).
# PEER=path overrides the peer.
#
# The peer runs on one process (it has no parallel evaluation); Snakebot with its default scoring (the
# first trial, the confirming trial at 2x sub-steps where it can change the result) on THREADS threads.
# Its genomes/s is generation 0's evaluations over its wall time (history.csv). docs/PERFORMANCE.md.
set -euo pipefail
cd "$(dirname "$0")/.."
pop=${1:-40}
threads=${2:-2}
substeps=${3:-5}
peer=${PEER:-../shared/peers/deap_pyode_snake.py}
[[ -f $peer ]] || { echo "compare_peer: no peer at $peer (set PEER=path)" >&2; exit 2; }
[[ -x build/snakebot ]] || { echo "compare_peer: build/snakebot missing: run bash scripts/setup.sh" >&2; exit 2; }
if ! /usr/bin/python3 -c 'import ode, deap' 2>/dev/null; then
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends python3-deap python3-pyode >/dev/null
fi

peer_line=$(/usr/bin/python3 "$peer" "$pop" 0 1 29.84 "$substeps" 20 | grep '^RESULT')
peer_rate=$(sed -n 's/.*evals_per_s=\([0-9.]*\).*/\1/p' <<<"$peer_line")

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
build/snakebot evolve --seed 1 --set gp.population="$pop" --set gp.generations=0 --set physics.substeps="$substeps" --threads "$threads" \
  --out "$out/run" >/dev/null 2>&1
ours=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
                { printf "%.3f", $col["evaluations"] / $col["seconds"] }' "$out/run/history.csv")

echo "physics: $substeps sub-steps per control step (both)"
echo "peer (DEAP + PyODE, 1 process):        $peer_rate trials/s   [$peer_line]"
echo "snakebot evolve ($threads threads, default scoring): $ours genomes/s"
awk -v a="$ours" -v b="$peer_rate" 'BEGIN { printf "ratio: %.2fx\n", a / b }'
