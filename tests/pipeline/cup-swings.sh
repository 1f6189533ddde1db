#!/bin/sh
# cup-sim --plan short|long: the two demonstrations miss with opposite signs,
# and the swing halfway between them (their mean, sample by sample) catches.
set -eu
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cd "$scratch"
cup-sim --plan short > short.csv
cup-sim --plan long > long.csv
outcomes=$(cat short.csv long.csv | cup-sim | grep . | tail -2)
grep -v '^#' short.csv > a.txt
grep -v '^#' long.csv > b.txt
mean=$(paste -d, a.txt b.txt | awk -F, 'NR == 1 {print "# kind=trajectory"; print "t,x,z"; next}
  NF == 6 {printf "%.17g,%.17g,%.17g\n", $1, ($2 + $5) / 2, ($3 + $6) / 2}' | cup-sim | grep . | tail -1)
echo "short, long: $outcomes" | tr '\n' ' '; echo; echo "halfway: $mean"
echo "$outcomes" | awk -F, 'NR == 1 {s = $2} NR == 2 {l = $2} END{exit !(s < -0.05 && l > 0.05)}'
echo "$mean" | awk -F, '{exit !($1 == 1)}'
