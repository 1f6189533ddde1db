#!/bin/sh
# Stage 3 end to end (issue 6): the inclination task at three targets, each
# 0.05 rad steeper than the stage-2 throw there (outside the manifold), by
# PoWER and by CMA-ES from manifold-learn's result; then the learned movement
# is thrown again by throw-sim, independently of the learner, and must land
# within 0.01 m at 1 degree of the target angle. And ball in a cup from the
# single short demonstration with PoWER alone: the output swing, run again
# through cup-sim, is caught.
set -eu
. "$DMPTK_SOURCE/tests/pipeline/lib.sh"
scratch_with_db throw-db
fail=0
settings="--weights angle=16 --reward-scale 0.002 --sigma w=0.05,g=0.01,tau=0.01 --tolerance x+y=0.01,angle=0.0174533 --max-rollouts 3000"
for target in "2.5 0.25" "2.1 0.1" "3.0 0.4"; do
  set -- $target
  manifold-learn -q --db db --basis 10 --target "x=$1,y=$2" --env throw-sim -o stage2.dmp
  angle=$(dmp-run stage2.dmp | throw-sim | awk -F, 'NR == 3 { printf "%.6f", $4 - 0.05 }')
  for method in power cmaes; do
    # shellcheck disable=SC2086
    power-learn -q $settings --method $method --seed 3 --target "x=$1,y=$2,angle=$angle" --env throw-sim -o out.dmp < stage2.dmp
    reached=$(sed -n 's/^# reached=//p' out.dmp) rollouts=$(sed -n 's/^# rollouts=//p' out.dmp)
    verdict=$(dmp-run out.dmp | throw-sim | awk -F, -v x="$1" -v y="$2" -v a="$angle" 'NR == 3 {
      p = sqrt(($2 - x) ^ 2 + ($3 - y) ^ 2); q = $4 - a; q = q < 0 ? -q : q
      printf "%s: lands %.4f m off, angle %.3f deg off", (p <= 0.01 && q <= 0.0174533) ? "ok" : "FAIL", p, q * 57.29578 }')
    case "$verdict" in ok*) [ "$reached" = 1 ] || verdict="FAIL (reached=$reached) $verdict" ;; esac
    echo "$verdict; ($1, $2) at $angle rad, $method, $rollouts roll-outs"
    case "$verdict" in ok*) ;; *) fail=1 ;; esac
  done
done
dmp-fit --method ls --basis 15 "$DMPTK_SOURCE/data/cup-db/examples/1.csv" > short.dmp
power-learn -q --target closest=0 --reward-scale 0.01 --success caught --env cup-sim --seed 1 -o caught.dmp < short.dmp
caught=$(dmp-run caught.dmp | cup-sim | awk -F, 'NR == 3 { print $1 }')
rollouts=$(sed -n 's/^# rollouts=//p' caught.dmp)
if [ "$caught" = 1 ]; then echo "ok: ball in a cup from the short demonstration, caught after $rollouts roll-outs"
else echo "FAIL: ball in a cup from the short demonstration not caught ($rollouts roll-outs)"; fail=1; fi
exit $fail
