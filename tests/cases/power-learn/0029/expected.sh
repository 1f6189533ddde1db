# A linear outcome (power-learn(1), Methods, model, --broyden): the probes' Jacobian is
# sigma_0 B (B orthonormal) and Broyden's update keeps it exact, so each step goes straight at
# the target (cosine 1) at the trust radius, which doubles after each: 1, 2 sigma_0, and
# the best probe is 4.47 +- 1 sigma_0 away, so the third step (at most 4) lands on (1.2, 0.9):
# the start, 2 probes and 3 steps; 4 updates (the probe set and the steps).
awk 'BEGIN { print "status 0"; print "reached,1"; print "rollouts,6"; print "updates,4"
  printf "step,1,%.9f,%.9f\n", 1, 1; printf "step,2,%.9f,%.9f\n", 2, 1; printf "step,3,within-4,%.9f\n", 1
  printf "last,%.9f,%.9f\n", 1.2, 0.9 }'
