#!/usr/bin/env bash
# Trial-farm figures for docs/CLUSTER.md "Measured", on this machine:
#   1. cost per genome: a run of very short trials (trial.steps=2), so that what the farm adds -- bytes per
#      job and microseconds per job beyond its trial (hand-out, transfer, parsing, polling) -- is most of it;
#   2. efficiency: one fixed run (population POP, generations 0-GENS, default trials) in one process and on
#      1, 2 and 3 ranks of --threads 1 (3 ranks on 2 cores: --oversubscribe), wall time and the farm line
#      (slots busy = trial time / (batch wall time x slots)).
# Every run is also checked to give the one-process history (the identity the tests guard).
# Usage: scripts/bench_farm.sh [SNAKEBOT] [WORKDIR]   Environment: POP (default 40), GENS (default 2).
set -euo pipefail
snakebot=${1:-build/snakebot}
work=${2:-$(mktemp -d)}
pop=${POP:-40} gens=${GENS:-2}
mpi=(mpirun --allow-run-as-root --oversubscribe)
echo "cores: $(nproc); load average: $(cut -d' ' -f1-3 /proc/loadavg); work in $work"
strip_seconds() { cut -d, -f1-11 "$1"; }

echo "== cost per genome (trial.steps=2, population 200, generations 0-3)"
short=(--seed 1 --threads 1 --set trial.steps=2 --set gp.population=200 --set gp.generations=3)
for np in 2 3; do
  echo "$np ranks: $("${mpi[@]}" -np "$np" "$snakebot" evolve "${short[@]}" --out "$work/short_np$np" 2>&1 >/dev/null | grep '^farm:')"
done
echo "2 ranks, rank 0 handing out only: $("${mpi[@]}" -np 2 "$snakebot" evolve "${short[@]}" --rank0-threads 0 \
  --out "$work/short_np2_r0" 2>&1 >/dev/null | grep '^farm:')"

echo "== efficiency (population $pop, generations 0-$gens, default trials)"
budget=(--seed 1 --threads 1 --set gp.population="$pop" --set gp.generations="$gens" --set gp.stagnation=1000)
start=$(date +%s.%N)
"$snakebot" evolve --quiet "${budget[@]}" --out "$work/one" >/dev/null
echo "1 process: $(echo "$(date +%s.%N) - $start" | bc) s"
for np in 1 2 3; do
  start=$(date +%s.%N)
  line=$("${mpi[@]}" -np "$np" "$snakebot" evolve "${budget[@]}" --out "$work/np$np" 2>&1 >/dev/null | grep '^farm:')
  echo "$np ranks: $(echo "$(date +%s.%N) - $start" | bc) s; $line"
  [[ $(strip_seconds "$work/one/history.csv") == $(strip_seconds "$work/np$np/history.csv") ]] \
    || { echo "history differs from one process" >&2; exit 1; }
done
