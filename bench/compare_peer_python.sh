#!/usr/bin/env bash
# The peer from Python: the DEAP + PyODE reference of ../shared/peers/ against the same DEAP GP with its
# evaluation swapped for snakebot.evaluate_many (examples/deap_gp_evaluate_many.py), both on one core
# (taskset -c CORE), one random generation of POPULATION genomes at the same physics (segment mass 1 =
# density 29.84, SUBSTEPS sub-steps, servo gain 20), REPEATS times in alternation; prints every rate and
# the medians (docs/PERFORMANCE.md "The peer from Python").
#
#   bash bench/compare_peer_python.sh [POPULATION] [REPEATS] [SUBSTEPS] [CORE]     defaults 40 3 5 1
#
# Snakebot runs twice: --plain (the seed's plain fitness, one simulation per genome, as the peer) and with
# its default scoring (the confirming trial at 2x the sub-steps for every valid, moving genome).
set -euo pipefail
cd "$(dirname "$0")/.."
pop=${1:-40} repeats=${2:-3} substeps=${3:-5} core=${4:-1}
peer=${PEER:-../shared/peers/deap_pyode_snake.py}
[[ -f $peer ]] || { echo "compare_peer_python: no peer at $peer (set PEER=path)" >&2; exit 2; }
[[ -f build/python/snakebot/__init__.py ]] || { echo "compare_peer_python: build the module first (scripts/setup.sh)" >&2; exit 2; }
rate() { sed -n 's/.*evals_per_s=\([0-9.]*\).*/\1/p'; }
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
peer_rates=() plain_rates=() default_rates=()
for ((r = 1; r <= repeats; ++r)); do
  peer_rates+=("$(taskset -c "$core" /usr/bin/python3 "$peer" "$pop" 0 1 29.84 "$substeps" 20 | rate)")
  plain_rates+=("$(PYTHONPATH=build/python taskset -c "$core" /usr/bin/python3 examples/deap_gp_evaluate_many.py \
    "$pop" 0 1 --plain --set physics.substeps="$substeps" | rate)")
  default_rates+=("$(PYTHONPATH=build/python taskset -c "$core" /usr/bin/python3 examples/deap_gp_evaluate_many.py \
    "$pop" 0 1 --set physics.substeps="$substeps" | rate)")
done
peer=$(printf '%s\n' "${peer_rates[@]}" | median)
plain=$(printf '%s\n' "${plain_rates[@]}" | median)
default=$(printf '%s\n' "${default_rates[@]}" | median)
echo "physics: $substeps sub-steps (both); $pop genomes; $repeats repeats on core $core"
echo "peer (DEAP + PyODE):                        ${peer_rates[*]} -> median $peer trials/s"
echo "DEAP + snakebot.evaluate_many, --plain:     ${plain_rates[*]} -> median $plain genomes/s"
echo "DEAP + snakebot.evaluate_many, default:     ${default_rates[*]} -> median $default genomes/s"
awk -v a="$plain" -v b="$peer" 'BEGIN { printf "ratio, plain (one simulation each): %.2fx\n", a / b }'
