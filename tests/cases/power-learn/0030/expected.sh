# A linear outcome (power-learn(1), Methods, model, --shrink): one probe, the least-squares
# step on its line, then both directions of the plane probed at H max(e_c / e_0, F) from the
# centre (ratio 1), and the step onto (1.2, 0.9): 6 roll-outs, 4 updates.
awk 'BEGIN { print "status 0"; print "reached,1"; print "rollouts,6"; print "updates,4"
  printf "probe,4,%.9f\nprobe,5,%.9f\n", 1, 1; printf "last,%.9f,%.9f\n", 1.2, 0.9 }'
