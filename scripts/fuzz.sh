#!/usr/bin/env bash
# Coverage-guided fuzzing of every parser of outside data (docs/HARDENING.md): builds the libFuzzer targets
# of tests/fuzz/ (clang, ASan + UBSan, into build-asan/) and runs each for a while.
#   bash scripts/fuzz.sh [--time SECONDS] [--merge] [TARGET...]
#     --time S   seconds per target (default 60)
#     --merge    afterwards fold the inputs that found new coverage into tests/fuzz/corpus/TARGET (to commit)
#     TARGET     genome_xml config recording checkpoint migrant damage_spec (default: all)
# Inputs found go to build-asan/fuzz/corpus/TARGET (kept between runs); a crash, leak or broken property
# stops the target and leaves its input in build-asan/fuzz/crashes/; the script then exits 1. A crash found
# becomes a regression input: copy it into tests/fuzz/regressions/TARGET/ with the fix, and every build
# replays it (ctest -R fuzz_replay).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD

seconds=60
merge=0
targets=()
while (($#)); do
  case $1 in
    --time) seconds=${2:?"--time needs seconds"}; shift 2 ;;
    --merge) merge=1; shift ;;
    -*) echo "fuzz: unknown option $1" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
[[ $seconds =~ ^[0-9]+$ && $seconds -gt 0 ]] || { echo "fuzz: --time must be a positive number of seconds" >&2; exit 2; }
if ((${#targets[@]} == 0)); then
  for f in tests/fuzz/*_fuzz.cpp; do n=$(basename "$f" _fuzz.cpp); targets+=("$n"); done
fi
for t in "${targets[@]}"; do
  [[ -f tests/fuzz/${t}_fuzz.cpp ]] || { echo "fuzz: no target $t (tests/fuzz/${t}_fuzz.cpp)" >&2; exit 2; }
done

bash scripts/setup.sh --sanitize address
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

out=build-asan/fuzz
mkdir -p "$out/crashes"
failed=()
printf '%-12s %10s %8s %8s %8s  %s\n' target seconds execs cov corpus result
for t in "${targets[@]}"; do
  bin=build-asan/${t}_fuzz
  [[ -x $bin ]] || { echo "fuzz: $bin was not built (migrant needs MPI)" >&2; failed+=("$t"); continue; }
  mkdir -p "$out/corpus/$t" "tests/fuzz/regressions/$t"
  log=$out/$t.log
  result=ok
  # One process, -timeout: an input that takes 10 s is a finding (a hang); -rss_limit_mb: 2 GB of memory
  # for one input is a finding (the limits of docs/HARDENING.md are far below it).
  if ! "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$out/crashes/$t-" "$out/corpus/$t" "tests/fuzz/corpus/$t" "tests/fuzz/regressions/$t" \
      >"$log" 2>&1; then
    result="FAILED: $(grep -m1 -E 'ERROR|fuzz property broken|deadly signal|Test unit written' "$log" || echo see "$log")"
    failed+=("$t")
  fi
  execs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | awk '{print $2}' | tail -1)
  cov=$(grep -oE '#[0-9]+.*cov: [0-9]+' "$log" | tail -1 | grep -oE 'cov: [0-9]+' | awk '{print $2}')
  corpus=$(find "$out/corpus/$t" "tests/fuzz/corpus/$t" -type f | wc -l)
  printf '%-12s %10s %8s %8s %8s  %s\n' "$t" "$seconds" "${execs:-?}" "${cov:-?}" "$corpus" "$result"
  if ((merge)) && [[ $result == ok ]]; then
    "$bin" -merge=1 "tests/fuzz/corpus/$t" "$out/corpus/$t" >>"$log" 2>&1
  fi
done
if ((${#failed[@]})); then
  echo "fuzz: findings in ${failed[*]}; inputs in $root/$out/crashes/, logs in $root/$out/*.log" >&2
  exit 1
fi
