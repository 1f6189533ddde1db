#!/bin/sh
# dmp-fit < demo | dmp-run reproduces each shipped demonstration with an RMS
# error <= 1 % of each DOF's range; the noisy one (5 mm) with --method ceres,
# measured against its noise-free truth. traj-compare interpolates independently
# of the library's own reproduction report.
set -eu
d=$DMPTK_SOURCE/data/demos
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
fail=0
check() { # truth input [dmp-fit options]
  truth=$1 input=$2
  shift 2
  dmp-fit "$@" < "$input" | dmp-run > "$w/run.csv"
  if traj-compare "$truth" "$w/run.csv" 1 > "$w/report"; then r=ok; else r=FAIL; fail=1; fi
  echo "$r $(basename "$input") $*"
  sed 's/^/    /' "$w/report"
}
for demo in min-jerk overshoot sine-ramp joints-7dof-500hz; do
  check "$d/$demo.csv" "$d/$demo.csv"
done
check "$d/noisy-5mm.truth.csv" "$d/noisy-5mm.csv" --method ceres
# The 1 % bound must be able to fail: ls (forcing-term least squares) on the noisy data
# misses it (the default traj, 0.8 %, does not).
if dmp-fit --method ls < "$d/noisy-5mm.csv" | dmp-run | traj-compare "$d/noisy-5mm.truth.csv" /dev/stdin 1 > /dev/null; then
  echo "FAIL: ls on noisy data unexpectedly within 1 %"; fail=1
fi
exit $fail
