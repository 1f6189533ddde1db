# The closed form of a linear outcome (power-learn(1), Methods, model): k = 2 probes at
# H sigma_0 = 0.05 from the start, then one step onto the target (1.2, 0.9): k + 2 roll-outs.
awk 'BEGIN { k = 2; print "status 0"; print "reached,1"; print "rollouts," k + 2; print "updates,2"
  for (i = 2; i <= k + 1; i++) printf "probe,%d,%.9f\n", i, 1 * 0.05
  printf "last,%.9f,%.9f\n", 1.2, 0.9 }'
