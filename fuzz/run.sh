#!/bin/sh
# Runs libFuzzer targets on their seed corpora and prints a summary per target.
#
#   fuzz/run.sh BINDIR WORKDIR SECONDS TARGET...
#
# BINDIR holds the fuzz_* executables; new corpus units go to WORKDIR/corpus/<target>/
# (fuzz/corpus/<target>/ is read, never written), crash/leak/timeout/oom files to
# WORKDIR/artifacts/<target>/, the log to WORKDIR/<target>.log. Exit status 1 if any
# target found something.
set -u
here=$(cd "$(dirname "$0")" && pwd)
bin=$1 work=$2 time=$3
shift 3
status=0
for t in "$@"; do
  mkdir -p "$work/corpus/$t" "$work/artifacts/$t"
  # urdfdom itself leaks links that form a loop when it rejects a document
  # (fuzz/README.md); only that library's allocations are suppressed.
  LSAN_OPTIONS="suppressions=$here/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}" \
  "$bin/$t" -max_total_time="$time" -rss_limit_mb=2048 -timeout=10 -jobs=1 -workers=1 \
    -print_final_stats=1 -artifact_prefix="$work/artifacts/$t/" \
    "$work/corpus/$t" "$here/corpus/$t" > "$work/$t.log" 2>&1
  rc=$?
  # -jobs=1 writes the fuzzer's own output to fuzz-0.log in the current directory
  [ -f fuzz-0.log ] && cat fuzz-0.log >> "$work/$t.log" && rm -f fuzz-0.log
  done_line=$(grep -E '^#[0-9]+.*(DONE|pulse|NEW|REDUCE)' "$work/$t.log" | tail -1)
  execs=$(grep -E '^stat::number_of_executed_units' "$work/$t.log" | tail -1 | awk '{print $2}')
  speed=$(grep -E '^stat::average_exec_per_sec' "$work/$t.log" | tail -1 | awk '{print $2}')
  echo "$t: exit $rc, executions ${execs:-?}, exec/s ${speed:-?}"
  echo "  $(echo "$done_line" | grep -oE 'cov: [0-9]+ ft: [0-9]+ corp: [0-9]+/[0-9a-zA-Z]+')"
  for f in "$work/artifacts/$t"/*; do
    [ -f "$f" ] && echo "  FINDING: $f" && status=1
  done
done
exit $status
