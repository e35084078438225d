#!/usr/bin/env bash
# Island-model figures for docs/CLUSTER.md, on this machine:
#   1. throughput: trials per second with 1 and 2 MPI ranks (one island each, --threads 1), equal work
#      per rank, so perfect scaling doubles the figure;
#   2. quality: 2 islands of population P vs one population of 2P, equal trials per generation, the same
#      generations, over several seeds; prints the best fitness each reached.
# Usage: scripts/bench_islands.sh [SNAKEBOT] [WORKDIR]   (defaults: build/snakebot, a temporary directory)
# Environment: POP (per island, default 20), GENS (default 10), SEEDS (default "1 2 3").
set -euo pipefail
snakebot=${1:-build/snakebot}
work=${2:-$(mktemp -d)}
pop=${POP:-20} gens=${GENS:-10} seeds=${SEEDS:-1 2 3}
mpi=(mpirun --allow-run-as-root --oversubscribe)
echo "cores: $(nproc); population $pop per island, generations 0-$gens; work in $work"

rate() {  # trials per second of a combined or single history.csv: all trials over the wall time
  awk -F, 'NR > 1 { t += $col; s += $NF } END { printf "%.1f trials/s (%d trials in %.1f s)", t / s, t, s }' \
    col="$(head -1 "$1" | tr , '\n' | grep -n '^evaluations$' | cut -d: -f1)" "$1"
}
best() { awk -F, 'NR > 1 && (NR == 2 || $2 > m) { m = $2 } END { print m }' "$1"; }  # best of any generation
budget=(--threads 1 --set gp.generations="$gens" --set gp.stagnation=1000 --set gp.target_fitness=1e9)

for np in 1 2; do
  "${mpi[@]}" -np "$np" "$snakebot" evolve --islands --quiet --seed 1 "${budget[@]}" --set gp.population="$pop" \
    --out "$work/rate_np$np" >/dev/null
  echo "throughput, $np rank(s): $(rate "$work/rate_np$np/history.csv")"
done

for seed in $seeds; do
  "${mpi[@]}" -np 2 "$snakebot" evolve --islands --quiet --seed "$seed" "${budget[@]}" --set gp.population="$pop" \
    --out "$work/islands_s$seed" >/dev/null
  "$snakebot" evolve --quiet --seed "$seed" "${budget[@]}" --set gp.population=$((2 * pop)) \
    --out "$work/single_s$seed" >/dev/null
  echo "seed $seed: 2 islands x $pop best $(best "$work/islands_s$seed/history.csv"); one population of $((2 * pop)) best" \
       "$(best "$work/single_s$seed/history.csv")"
done
