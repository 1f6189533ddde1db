#!/bin/sh
# The same command gives the same bytes, text and binary, every method.
set -eu
f=$DMPTK_SOURCE/data/demos/noisy-5mm.csv
for m in lwr ls ceres; do
  a=$(dmp-fit --method $m "$f" | dmp-run | cksum)
  b=$(dmp-fit --method $m "$f" | dmp-run | cksum)
  test "$a" = "$b" || { echo "FAIL: $m differs between runs"; exit 1; }
  a=$(dmp-fit --binary --method $m "$f" | cksum)
  b=$(dmp-fit --binary --method $m "$f" | cksum)
  test "$a" = "$b" || { echo "FAIL: binary $m differs between runs"; exit 1; }
done
# Seeded environments: the same seed gives the same bytes, another seed other ones.
plan=$(throw-sim --plan 2,0 -q)
for options in "--camera 120 --noise 0.005 --dropout 0.1 --outliers 0.05" "--repeatability 0.002"; do
  a=$(printf '%s\n\n%s\n' "$plan" "$plan" | throw-sim $options --seed 7 | cksum)
  b=$(printf '%s\n\n%s\n' "$plan" "$plan" | throw-sim $options --seed 7 | cksum)
  c=$(printf '%s\n\n%s\n' "$plan" "$plan" | throw-sim $options --seed 8 | cksum)
  test "$a" = "$b" || { echo "FAIL: throw-sim $options --seed 7 differs between runs"; exit 1; }
  test "$a" != "$c" || { echo "FAIL: throw-sim $options: seeds 7 and 8 give the same output"; exit 1; }
done
a=$(throw-sim --plan 3.5,0 --plan 1.5,0.5 -q | cksum)
b=$(throw-sim --plan 3.5,0 --plan 1.5,0.5 -q | cksum)
test "$a" = "$b" || { echo "FAIL: throw-sim --plan differs between runs"; exit 1; }
echo ok
