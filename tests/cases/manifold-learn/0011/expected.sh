# sh expected.sh > expout: the failure after 3 roll-outs, then the closed form
# of 0001 (eq. (14), alpha = 1, o(s) = s/2 + 1/4) for the resumed run.
awk 'BEGIN {
  print "status 1"
  print "manifold-learn: environment '\''sh env.sh 0.005 3'\'': it exited with status 0 after 3 roll-outs (roll-out 4)"
  print "3"; print "no output"; print "status 0"
  print "# kind=rollout-log"; print "# tool=manifold-learn"; print "# db=db"
  print "# target=s=0.625"; print "# method=const"; print "rollout,p.s,s,error,reward"
  s = 0.625
  for (m = 1; m <= 4; m++) {
    o = s / 2 + 0.25; e = 0.625 - o
    printf "%d,%.17g,%.17g,%.17g,%.17g\n", m, s, o, e, exp(-e)
    last = s; err = e; s += e
  }
  printf "learned_error,%.17g\nreached,1\nrollouts,4\nupdates,3\nquery,%.17g\n4\n", err, last
}'
