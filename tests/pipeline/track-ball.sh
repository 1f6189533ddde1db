#!/bin/sh
# throw-sim --camera | track-ball: 100 seeded 120 Hz views of a 3 m throw with
# 5 mm noise and 5 % gross outliers. The robust fit lands within 1 cm (median),
# plain least squares does much worse (at least 5 times the robust median).
set -eu
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cd "$scratch"
throw-sim --plan 3,0 -q > plan.csv
truth=$(throw-sim plan.csv | grep . | tail -1 | cut -d, -f2,3)
i=0; : > plans.csv
while [ $i -lt 100 ]; do cat plan.csv >> plans.csv; i=$((i + 1)); done
throw-sim --camera 120 --noise 0.005 --outliers 0.05 --seed 1 plans.csv > seen.csv
median() {  # loss -> median landing error over the 100 throws
  track-ball --loss "$1" seen.csv | awk -F, -v truth="$truth" 'BEGIN{split(truth, p, ",")}
    NR > 2 && NF > 0 {print sqrt(($2 - p[1])^2 + ($3 - p[2])^2)}' | sort -g | awk '{a[NR] = $1} END{
    if (NR != 100) {print "expected 100 rows, got " NR > "/dev/stderr"; exit 1}
    printf "%.6g\n", (a[50] + a[51]) / 2}'
}
huber=$(median huber) cauchy=$(median cauchy) plain=$(median none)
echo "median landing error: huber $huber m, cauchy $cauchy m, plain least squares $plain m"
awk -v h="$huber" -v c="$cauchy" -v p="$plain" 'BEGIN{exit !(h < 0.01 && c < 0.01 && p > 5 * h)}'
