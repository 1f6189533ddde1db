#!/bin/sh
# The whole test suite on a loaded machine, for the proof that it never flakes:
# starts BUSY busy loops (default 4), runs the suite RUNS times in a row (default 3),
# prints per run its ctest summary line and its wall time, stops the busy loops
# (by their pids) on any exit, and exits 1 if any run failed.
#
#   sh tests/loaded.sh                      from the source tree (or: make test-loaded)
#   BUSY=4 RUNS=3 sh tests/loaded.sh
#
# Each run is `make test` (which builds the sanitizer build first, then runs ctest
# with -j JOBS in it). LOADED_CTEST_ARGS, when set, runs instead
# `ctest --output-on-failure -j JOBS $LOADED_CTEST_ARGS` in the build directory ASAN
# (default build/asan, already built), e.g. to try the script itself on a few
# tests: LOADED_CTEST_ARGS='-R cases.dmp-db' RUNS=1 BUSY=1 sh tests/loaded.sh
# Each run's full output is kept in LOADED_LOGS (default build/loaded) as run-N.log.
# Ctrl-C stops the current run (the terminal signals the whole foreground group) and
# the script; a TERM sent to the script alone takes effect when the current run ends.
# Either way the busy loops are killed, by their pids.
set -u
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/.." && pwd)
busy=${BUSY:-4}
runs=${RUNS:-3}
jobs=${JOBS:-$(nproc 2>/dev/null || echo 2)}
asan=${ASAN:-build/asan}
logs=${LOADED_LOGS:-$src/build/loaded}
case $busy$runs in *[!0-9]*) echo "loaded.sh: BUSY and RUNS must be whole numbers" >&2; exit 2 ;; esac
mkdir -p "$logs" || exit 1

pids=
stop_busy() {
  for pid in $pids; do kill "$pid" 2>/dev/null; done
  for pid in $pids; do wait "$pid" 2>/dev/null; done
  pids=
}
trap 'stop_busy' EXIT
trap 'exit 130' INT
trap 'exit 143' TERM HUP

i=0
while [ "$i" -lt "$busy" ]; do
  sh -c 'while :; do :; done' &
  pids="$pids $!"
  i=$((i + 1))
done
echo "loaded.sh: $busy busy loops (pids$pids), $runs runs"

failed=0
run=1
while [ "$run" -le "$runs" ]; do
  log=$logs/run-$run.log
  start=$(date +%s)
  if [ -n "${LOADED_CTEST_ARGS:-}" ]; then
    (cd "$src/$asan" && ctest --output-on-failure -j "$jobs" $LOADED_CTEST_ARGS) >"$log" 2>&1
  else
    make -C "$src" test JOBS="$jobs" ASAN="$asan" >"$log" 2>&1
  fi
  status=$?
  seconds=$(($(date +%s) - start))
  summary=$(grep -E '^[0-9]+% tests passed' "$log" | tail -n 1)
  [ -n "$summary" ] || summary="(no ctest summary: see $log)"
  if [ "$status" -eq 0 ]; then verdict=ok; else verdict="FAIL (status $status)"; failed=$((failed + 1)); fi
  echo "run $run: $verdict, ${seconds} s: $summary"
  [ "$status" -eq 0 ] || grep -E '^[[:space:]]*[0-9]+ - .*\((Failed|Timeout|SEGFAULT|Subprocess|Exception|Not Run)' "$log" | sed 's/^/  /'
  run=$((run + 1))
done
echo "loaded.sh: $failed of $runs runs failed (logs in $logs)"
[ "$failed" -eq 0 ]
