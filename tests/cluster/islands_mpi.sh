#!/usr/bin/env bash
# Real-MPI checks of `evolve --islands` (CTest islands.mpi.*): two ranks, tiny budgets (population 10,
# generations 0-4, 40-step trials, migration into generations 2 and 4). Usage:
#   islands_mpi.sh CASE SNAKEBOT MPIEXEC WORKDIR     CASE: migration | determinism | resume | corrupt | single | lock
set -euo pipefail
case_name=$1 snakebot=$2 mpiexec=$3 work=$4
rm -rf "$work" && mkdir -p "$work"

budget=(--seed 7 --threads 1 --set gp.population=10 --set gp.generations=4 --set trial.steps=40)
islands() {  # islands NP OUT [extra flags]
  local np=$1 out=$2
  shift 2
  "$mpiexec" --allow-run-as-root --oversubscribe -np "$np" "$snakebot" evolve --islands --quiet "${budget[@]}" \
    --migration-interval 2 --migrants "${MIGRANTS:-2}" --out "$out" "$@" >/dev/null
}
fail() { echo "FAIL: $*" >&2; exit 1; }

# The files of a run that must be equal between equal runs: everything but the wall-time columns.
same_results() {  # same_results DIR_A DIR_B
  python3 - "$1" "$2" <<'PY'
import csv, json, sys, pathlib
a, b = map(pathlib.Path, sys.argv[1:])
def table(p):
    rows = list(csv.reader(open(p)))
    return [r[:-1] for r in rows]          # seconds is the last column
files = ["history.csv"] + [str(p.relative_to(a)) for p in sorted(a.glob("islands/*/history.csv"))]
for f in files:
    if table(a / f) != table(b / f): sys.exit(f"differs: {f}")
for f in ["best.xml", "migration.log"] + [str(p.relative_to(a)) for p in sorted(a.glob("islands/*/best.xml"))]:
    if (a / f).read_text() != (b / f).read_text(): sys.exit(f"differs: {f}")
ra, rb = (json.load(open(d / "archipelago.json")) for d in (a, b))
for r in (ra, rb):
    for row in r["history"]: row.pop("seconds")
if ra != rb: sys.exit("differs: archipelago.json")
slot = ra["checkpoint_slot"]
for p in sorted(a.glob(f"islands/*/checkpoint_{slot}.json")):
    ca, cb = json.load(open(p)), json.load(open(b / p.relative_to(a)))
    for c in (ca, cb):
        for row in c["history"]: row.pop("seconds")
    if ca != cb: sys.exit(f"differs: {p.relative_to(a)}")
PY
}

# How many genomes the final populations of islands 0 and 1 share (XML text).
shared_genomes() {
  python3 - "$1" <<'PY'
import json, sys, pathlib
d = pathlib.Path(sys.argv[1])
slot = json.load(open(d / "archipelago.json"))["checkpoint_slot"]
pops = [set(json.load(open(d / f"islands/island_{r}/checkpoint_{slot}.json"))["population"]) for r in (0, 1)]
print(len(pops[0] & pops[1]))
PY
}

case $case_name in
  migration)
    islands 2 "$work/run"
    for f in history.csv best.xml migration.log archipelago.json islands/island_0/history.csv \
             islands/island_1/history.csv islands/island_0/best.xml islands/island_1/best.xml; do
      [[ -s $work/run/$f ]] || fail "missing $f"
    done
    "$snakebot" validate "$work/run/best.xml" >/dev/null || fail "best.xml is not a valid genome"
    # Generations 2 and 4, both directions of the ring, 2 migrants each: 8 accepted arrivals, no rejection.
    accepted=$(grep -c $'\taccepted\t' "$work/run/migration.log" || true)
    [[ $accepted == 8 ]] || fail "expected 8 accepted migrants, migration.log has $accepted"
    ! grep -q $'\trejected\t' "$work/run/migration.log" || fail "unexpected rejection"
    for g in 2 4; do
      grep -q "^$g"$'\t0\t1\taccepted' "$work/run/migration.log" || fail "no migrant 0 -> 1 at generation $g"
      grep -q "^$g"$'\t1\t0\taccepted' "$work/run/migration.log" || fail "no migrant 1 -> 0 at generation $g"
    done
    [[ $(wc -l <"$work/run/history.csv") == 6 ]] || fail "history.csv should have a header and generations 0-4"
    # The migrants entered the receiving populations: the last (migration) generation of the two islands
    # shares genomes, which two independently seeded islands without migration do not.
    [[ $(shared_genomes "$work/run") -ge 2 ]] || fail "migrants are not in the receiving population"
    MIGRANTS=0 islands 2 "$work/none"
    [[ $(shared_genomes "$work/none") == 0 ]] || fail "islands share genomes without migration"
    ;;
  determinism)
    islands 2 "$work/a"
    islands 2 "$work/b"
    same_results "$work/a" "$work/b" || fail "two runs with one seed differ"
    ;;
  resume)
    islands 2 "$work/full"
    # The job dies (MPI_Abort on rank 0) after writing generation 2's island checkpoints, before committing.
    if SNAKEBOT_TEST_ABORT_BEFORE_COMMIT=2 islands 2 "$work/killed" 2>/dev/null; then fail "the job did not abort"; fi
    [[ $(python3 -c "import json;print(json.load(open('$work/killed/archipelago.json'))['generations_done'])") == 2 ]] \
      || fail "the killed run should have committed generations 0 and 1"
    "$mpiexec" --allow-run-as-root --oversubscribe -np 2 "$snakebot" evolve --islands --quiet --threads 1 \
      --resume "$work/killed" >/dev/null
    same_results "$work/full" "$work/killed" || fail "kill-and-resume differs from the uninterrupted run"
    # A finished run is not resumed, and the message comes once (from rank 0), exit status 2.
    set +e
    err=$("$mpiexec" --allow-run-as-root --oversubscribe -np 2 "$snakebot" evolve --islands --threads 1 \
          --resume "$work/full" 2>&1 >/dev/null)
    status=$?
    set -e
    [[ $status -ne 0 ]] || fail "resuming a finished run succeeded"
    [[ $(grep -c "already finished" <<<"$err") == 1 ]] || fail "expected one 'already finished' line, got: $err"
    ;;
  corrupt)
    SNAKEBOT_TEST_CORRUPT_MIGRANT=1 islands 2 "$work/run"
    grep -q "^2"$'\t0\t1\trejected\t'".\+" "$work/run/migration.log" || fail "corrupted migrant 0 -> 1 not rejected"
    [[ $(grep -c $'\trejected\t' "$work/run/migration.log") == 2 ]] || fail "expected 2 rejections (generations 2, 4)"
    [[ $(grep -c $'\taccepted\t' "$work/run/migration.log") == 6 ]] || fail "the other migrants should be accepted"
    ;;
  lock)
    # Rank 0 holds the archipelago directory (core/dir_lock.h): a second job on it, new or --resume, stops
    # at once with one line naming the holder, exit 2, and the first job's files are untouched.
    "$mpiexec" --allow-run-as-root --oversubscribe -np 2 "$snakebot" evolve --islands --quiet --seed 7 --threads 1 \
      --set gp.population=10 --set gp.generations=1000 --set gp.stagnation=1000 --set trial.steps=40 \
      --out "$work/run" >/dev/null 2>&1 &
    first=$!
    for _ in $(seq 600); do grep -q "^pid " "$work/run/.lock" 2>/dev/null && break; sleep 0.1; done
    grep -q "^pid " "$work/run/.lock" || fail "the first job never locked its directory"
    config=$(cat "$work/run/config.toml")
    for again in "--out $work/run --seed 8" "--resume $work/run"; do
      set +e
      # shellcheck disable=SC2086  # $again is two words on purpose
      err=$("$mpiexec" --allow-run-as-root --oversubscribe -np 2 "$snakebot" evolve --islands --quiet --threads 1 \
            $again 2>&1 >/dev/null)
      status=$?
      set -e
      [[ $status -ne 0 ]] || fail "a second job ($again) ran beside the first"
      [[ $(grep -c "$work/run: in use by pid" <<<"$err") == 1 ]] || fail "expected one 'in use by' line, got: $err"
    done
    kill "$first" 2>/dev/null || true
    wait "$first" 2>/dev/null || true
    [[ $(cat "$work/run/config.toml") == "$config" ]] || fail "the second job changed config.toml"
    ;;
  single)
    # One island is today's evolve: same seed, same history.
    islands 1 "$work/island"
    "$snakebot" evolve --quiet "${budget[@]}" --out "$work/plain" >/dev/null
    python3 - "$work/island/islands/island_0/history.csv" "$work/plain/history.csv" <<'PY' || fail "K=1 differs from evolve"
import csv, sys
a, b = ([r[:-1] for r in csv.reader(open(p))] for p in sys.argv[1:])
sys.exit(0 if a == b else "differs")
PY
    ;;
  *) fail "unknown case $case_name" ;;
esac
echo "islands.mpi.$case_name: ok"
