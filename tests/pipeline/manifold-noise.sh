#!/bin/sh
# manifold-learn through the simulated vision and execution noise
# (throw-sim --camera 120 --noise 0.005 --outliers 0.05 --repeatability 0.002
# | track-ball): 0.05 m, the paper's real-robot precision, is reached within
# 4 roll-outs on average over 20 targets. Prints the true landing errors of
# the learned throws (thrown again without noise).
set -eu
. "$DMPTK_SOURCE/tests/pipeline/lib.sh"
scratch_with_db throw-db
awk 'BEGIN { srand(11); k = 0; while (k < 20) { x = 2.0 + 1.3 * rand(); y = 0.05 + 0.4 * rand(); printf "%.4f %.4f\n", x, y; k++ } }' > targets
i=0
while read -r x y; do
  i=$((i + 1))
  manifold-learn -q --db db --target "x=$x,y=$y" --precision 0.05 --method secant -o out \
    --env "throw-sim --camera 120 --noise 0.005 --outliers 0.05 --repeatability 0.002 --seed $i | track-ball"
  true_error=$(dmp-run out | throw-sim | grep . | tail -1 | awk -F, -v x="$x" -v y="$y" '{print sqrt(($2 - x)^2 + ($3 - y)^2)}')
  echo "$(sed -n 's/^# reached=//p' out) $(sed -n 's/^# rollouts=//p' out) $true_error"
done < targets | awk '{ if ($1 != 1) f++; k += $2; t += $3; if ($3 > m) m = $3 } END {
  printf "20 noisy targets: %.2f roll-outs on average to 0.05 m (measured), %d failures; true error mean %.4f m, worst %.4f m\n", k / NR, f, t / NR, m
  exit !(f == 0 && k / NR <= 4) }'
