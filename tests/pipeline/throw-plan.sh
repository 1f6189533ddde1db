#!/bin/sh
# throw-sim --plan hits each of the paper's targets (section V) to within 1 mm,
# within the joint limits, as throw-sim itself then simulates the planned
# trajectory; and the same through a DMP (dmp-fit | dmp-run | throw-sim).
set -eu
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cd "$scratch"
fail=0
check() {  # label, target x, target y, outcome row
  echo "$4" | awk -F, -v label="$1" -v tx="$2" -v ty="$3" '{
    e = sqrt(($2 - tx)^2 + ($3 - ty)^2); bad = !($1 == 1 && e <= 1e-3 && $14 == 0 && $15 == 0);
    printf "%s %s: landing (%s, %s), error %.3g m, limit excess %s rad, %s rad/s\n",
           bad ? "FAIL" : "ok", label, $2, $3, e, $14, $15; exit bad }' || fail=1
}
for target in 2.0,0 1.5,0.5 3.5,0 3.3,0.5; do
  tx=${target%,*} ty=${target#*,}
  throw-sim --plan "$target" -q > plan.csv
  check "plan $target" "$tx" "$ty" "$(throw-sim plan.csv | grep . | tail -1)"
  check "plan $target as a DMP" "$tx" "$ty" "$(dmp-fit -q plan.csv | dmp-run | throw-sim | grep . | tail -1)"
  # With drag: planned for the air, it hits in the air.
  check "plan $target with drag" "$tx" "$ty" "$(throw-sim --drag --plan "$target" -q | throw-sim --drag | grep . | tail -1)"
done
exit $fail
