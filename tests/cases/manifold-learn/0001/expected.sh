# The expected output (sh expected.sh > expout), from the closed form of
# eq. (14) on o(s) = s/2 + 1/4: s_(m+1) = s_m + (5/8 - o(s_m)).
awk 'BEGIN {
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
