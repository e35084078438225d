#!/usr/bin/env bash
# Real-MPI checks of one population farmed over the ranks (`mpirun -np K snakebot evolve|experiment` without
# --islands; CTest farm.mpi.*): tiny budgets (population 10, generations 0-2, 40-step trials). Usage:
#   farm_mpi.sh CASE SNAKEBOT MPIEXEC WORKDIR     CASE: identity | confirm | killed | flags | campaign
set -euo pipefail
case_name=$1 snakebot=$2 mpiexec=$3 work=$4
rm -rf "$work" && mkdir -p "$work"

budget=(--seed 7 --threads 1 --set gp.population=10 --set gp.generations=2 --set trial.steps=40)
mpi() {  # mpi NP ARGS...: snakebot under mpirun, stdout dropped
  local np=$1
  shift
  "$mpiexec" --allow-run-as-root --oversubscribe -np "$np" "$snakebot" "$@" >/dev/null
}
fail() { echo "FAIL: $*" >&2; exit 1; }

# Two run directories hold the same run: every file byte for byte, but the wall times -- the seconds
# column of history.csv and the "seconds" of every JSON object (the checkpoint's history) -- and the report
# pages, which show those times. Where a file names its own directory (the replay names its genome file),
# the directory counts as "DIR"; the run directories have the same name, which the figures show: A/run, B/run.
same_run() {  # same_run DIR_A DIR_B
  python3 - "$1" "$2" <<'PY'
import csv, io, json, sys, pathlib
a, b = (pathlib.Path(p).resolve() for p in sys.argv[1:])
def files(d):
    return sorted(str(p.relative_to(d)) for p in d.rglob("*") if p.is_file())
if files(a) != files(b): sys.exit(f"different files: {files(a)} vs {files(b)}")
def no_seconds(x):
    if isinstance(x, dict): return {k: no_seconds(v) for k, v in x.items() if k != "seconds"}
    if isinstance(x, list): return [no_seconds(v) for v in x]
    return x
def content(root, f):
    p = root / f
    text = p.read_text().replace(str(root.resolve()), "DIR")
    if p.suffix == ".csv":
        rows = list(csv.reader(io.StringIO(text)))
        if rows and "seconds" in rows[0]:
            c = rows[0].index("seconds")
            rows = [r[:c] + r[c + 1:] for r in rows]
        return rows
    if p.suffix == ".json": return no_seconds(json.loads(text))
    if p.suffix == ".html": return None  # the report page: built from the files compared here, with the times
    return text
for f in files(a):
    if content(a, f) != content(b, f): sys.exit(f"differs: {f}")
PY
}

generations_done() { python3 -c "import json,sys;print(len(json.load(open(sys.argv[1]))['history']))" "$1/checkpoint.json"; }

case $case_name in
  identity)
    # Defaults: every new genome's first and confirming trial in one job (fitness.confirm_top = 1).
    "$snakebot" evolve --quiet "${budget[@]}" --out "$work/plain/run" >/dev/null
    for np in 2 3; do
      mpi "$np" evolve --quiet "${budget[@]}" --out "$work/np$np/run"
      same_run "$work/plain/run" "$work/np$np/run" || fail "$np ranks differ from one process (--threads 1)"
    done
    ;;
  confirm)
    # Confirming trials in rounds (confirm_top < 1: jobs that carry the first trial's score) and NLopt's
    # local search, which asks for one trial at a time; rank 0 hands out only (--rank0-threads 0) on 3 ranks.
    extra=(--set fitness.confirm_top=0.3 --set gp.local_search_every=1 --set gp.local_search_method=subplex
           --set gp.local_search_trials=4)
    "$snakebot" evolve --quiet "${budget[@]}" "${extra[@]}" --out "$work/plain/run" >/dev/null
    mpi 3 evolve --quiet "${budget[@]}" "${extra[@]}" --rank0-threads 0 --out "$work/np3/run"
    same_run "$work/plain/run" "$work/np3/run" || fail "3 ranks (rank 0 handing out only) differ from one process"
    mpi 2 evolve --quiet "${budget[@]/--threads/--rank0-threads}" "${extra[@]}" --threads 2 --out "$work/np2t2/run"
    same_run "$work/plain/run" "$work/np2t2/run" || fail "2 ranks (rank 0: 1 thread, rank 1: 2) differ from one process"
    ;;
  killed)
    long=(--seed 7 --threads 1 --set gp.population=10 --set gp.generations=4 --set trial.steps=40)
    "$snakebot" evolve --quiet "${long[@]}" --out "$work/plain/run" >/dev/null
    # Rank 1, the only one running trials (--rank0-threads 0), dies (SIGKILL, like a node going down) when
    # its 12th job arrives: generation 0 has 10 (its 10 distinct genomes), so it dies inside generation 1.
    set +e
    SNAKEBOT_TEST_KILL_RANK=1:12 timeout 120 "$mpiexec" --allow-run-as-root --oversubscribe -np 2 "$snakebot" \
      evolve --quiet --rank0-threads 0 "${long[@]}" --out "$work/killed/run" >/dev/null 2>&1
    status=$?
    set -e
    [[ $status -ne 0 ]] || fail "the job with a dead rank succeeded"
    [[ $status -ne 124 ]] || fail "the job with a dead rank hung"
    [[ $(generations_done "$work/killed/run") == 1 ]] || fail "the killed run should hold generation 0 only"
    # Resumed on another number of ranks, it ends as the uninterrupted run.
    mpi 3 evolve --quiet --threads 1 --resume "$work/killed/run"
    same_run "$work/plain/run" "$work/killed/run" || fail "kill-and-resume differs from the uninterrupted run"
    ;;
  flags)
    # A farming flag with --islands, an island flag without it: one line (rank 0's), exit status 2.
    for args in "--islands --rank0-threads 1" "--migrants 3" "--topology all"; do
      set +e
      # shellcheck disable=SC2086  # $args is several words on purpose
      err=$("$mpiexec" --allow-run-as-root --oversubscribe -np 2 "$snakebot" evolve "${budget[@]}" $args \
            --out "$work/never" 2>&1 >/dev/null)
      status=$?
      set -e
      [[ $status -eq 2 ]] || fail "evolve $args: exit status $status, expected 2"
      lines=$(grep -c "^snakebot: " <<<"$err" || true)
      [[ $lines == 1 ]] || fail "evolve $args: expected one error line, got: $err"
      [[ ! -e $work/never ]] || fail "evolve $args wrote $work/never"
    done
    grep -q -- "--rank0-threads" <<<"$("$snakebot" evolve --rank0-threads 1 --out "$work/never" 2>&1 || true)" \
      || fail "--rank0-threads outside mpirun is not refused"
    ;;
  campaign)
    # The whole campaign, tiny: the same summary.json on 1 process and on 3 ranks.
    tiny=(--grid-levels 1 --set gp.population=12 --set gp.generations=1 --set trial.steps=20 --set world.box_count=8
          --set world.rugged_count=10 --threads 1 --quiet)
    "$snakebot" experiment paper --out "$work/one/paper" "${tiny[@]}" >/dev/null
    mpi 3 experiment paper --out "$work/three/paper" "${tiny[@]}"
    python3 - "$work/one/paper" "$work/three/paper" <<'PY' || fail "summary.json differs"
import json, sys
def same_but(x, d):  # wall times, and the directory's path (in the commands that reproduce it), set aside
    if isinstance(x, dict): return {k: same_but(v, d) for k, v in x.items() if "seconds" not in k}
    if isinstance(x, list): return [same_but(v, d) for v in x]
    if isinstance(x, str): return x.replace(d, "DIR")
    return x
a, b = (same_but(json.load(open(d + "/summary.json")), d) for d in sys.argv[1:])
sys.exit(0 if a == b else "differs")
PY
    ;;
  *) fail "unknown case $case_name" ;;
esac
echo "farm.mpi.$case_name: ok"
