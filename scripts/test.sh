#!/usr/bin/env bash
# Install and build if needed, then run the test suite (unit tests, real-simulator tests, CLI tests).
#   bash scripts/test.sh [CTEST ARGS...]           the whole suite on the default build (build/)
#   bash scripts/test.sh --sanitize address [--fast] [CTEST ARGS...]
#                                                  the suite under AddressSanitizer + UndefinedBehaviorSanitizer
#                                                  (build-asan/); --fast leaves out the long real-run tests
#   bash scripts/test.sh --sanitize thread [CTEST ARGS...]
#                                                  the tests of the parallel paths (TBB, threads) under
#                                                  ThreadSanitizer (build-tsan/)
# Sanitizer options and suppressions: tests/sanitizers/ and docs/HARDENING.md.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD

if [[ ${1:-} != --sanitize ]]; then
  bash scripts/setup.sh
  cd build
  exec ctest --output-on-failure -j"$(nproc)" "$@"
fi

kind=${2:?"--sanitize needs address or thread"}
shift 2
bash scripts/setup.sh --sanitize "$kind"
selection=()
case $kind in
  address)
    export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
    export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0"
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$root/tests/sanitizers/ubsan.supp"
    if [[ ${1:-} == --fast ]]; then
      shift
      # The long real-run tests (minutes each: whole experiments, evolutions, MPI jobs, browsers) run only
      # in the default build; so do DocumentedFigures, the docs' figures as the default build prints them
      # (15 processes of real trials), and CommittedCampaign*, the kept campaign's numbers as the default
      # build gives them (a trial per run). The jobs under mpirun (islands.mpi, farm.mpi, cluster.mpi) stay
      # out as well: Debian's Open MPI leaks its own allocations at MPI_Finalize, which LeakSanitizer
      # reports. Every other test runs here.
      selection=(-E '^(PaperCli|WorldTrial|ExperimentCli|GpEvolveCli|GpEvolveSim|ScoringSavings|DocumentedFigures|CommittedCampaign|Sections/CommittedCampaign|islands\.mpi|farm\.mpi|cluster\.mpi|browser_)')
    fi
    cd build-asan ;;
  thread)
    export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$root/tests/sanitizers/tsan.supp"
    # Every test that runs trials or reads genomes on several threads.
    selection=(-R 'Thread|Parallel|Robustness')
    cd build-tsan ;;
  *) echo "test: --sanitize address|thread, not $kind" >&2; exit 2 ;;
esac
exec ctest --output-on-failure -j"$(nproc)" "${selection[@]}" "$@"
