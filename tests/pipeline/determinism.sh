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
echo ok
