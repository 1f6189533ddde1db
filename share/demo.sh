#!/bin/sh
# `make demo`: the main job on the shipped data. For now (the foundation):
# fit each shipped demonstration, integrate the DMP, and print the
# reproduction error per degree of freedom. Usage: share/demo.sh BIN_DIR
set -eu
bin=$(cd "${1:-build/release/bin}" && pwd)
PATH=$bin:$PATH
cd "$(dirname "$0")/.."
d=data/demos
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "dmptk demo: fit each shipped demonstration with dmp-fit, integrate it with dmp-run"
echo
for demo in min-jerk overshoot sine-ramp joints-7dof-500hz; do
  echo "\$ dmp-fit --report $d/$demo.csv | dmp-run > $demo.run.csv"
  dmp-fit --report "$d/$demo.csv" 2>&1 >"$out/$demo.dmp" | sed 1d
  dmp-run < "$out/$demo.dmp" > "$out/$demo.run.csv"
  echo "  ($(grep -vc '^#' "$out/$demo.run.csv") lines of trajectory written)"
  echo
done
echo "\$ dmp-fit --method ceres --report-against $d/noisy-5mm.truth.csv $d/noisy-5mm.csv | dmp-run"
echo "  (5 mm motion-capture noise; error measured against the noise-free truth)"
dmp-fit --method ceres --report-against "$d/noisy-5mm.truth.csv" "$d/noisy-5mm.csv" 2>&1 >"$out/noisy.dmp" | sed 1d
echo
echo "\$ dmp-fit $d/min-jerk.csv | dmp-run --tau 2.4 --goal x=0.9 | tail -1   # slower, to a new goal"
dmp-fit "$d/min-jerk.csv" | dmp-run --tau 2.4 --goal x=0.9 | grep . | tail -1
