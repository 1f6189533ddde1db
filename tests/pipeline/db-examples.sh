#!/bin/sh
# dmp-generalize on the shipped throwing database: at each example's own query,
# dmp-generalize | dmp-run | throw-sim lands within 2 cm of that target.
set -eu
db=$DMPTK_SOURCE/data/throw-db
fail=0
for target in 2.0,0 1.5,0.5 3.5,0 3.3,0.5; do
  dmp-generalize -q --db "$db" --query "$target" | dmp-run | throw-sim | grep . | tail -1 |
    awk -F, -v q="$target" '{split(q, t, ","); e = sqrt(($2 - t[1])^2 + ($3 - t[2])^2); bad = !(NF == 15 && e <= 0.02);
      printf "%s query %s: lands at (%s, %s), %.3g m off\n", bad ? "FAIL" : "ok", q, $2, $3, e; exit bad}' || fail=1
done
exit $fail
