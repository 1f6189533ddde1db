# sh expected.sh > expout: e = sqrt(sum_c w_c (o_c - t_c)^2); r = exp(-e) or 1/(1 + e).
awk 'BEGIN {
  print "rollout,p.s,m,n,error,reward"
  e = sqrt(4 * 0.1 ^ 2 + 0.25 * 0.2 ^ 2)
  printf "1,0.5,0.5,0.3,%.17g,%.17g\nlearned_error,%.17g\nreached,0\n", e, exp(-e), e
  printf "1,0.5,0.5,0.3,%.17g,%.17g\nlearned_error,%.17g\nreached,0\n", e, 1 / (1 + e), e
  e = 0.1
  printf "1,0.5,0.5,0.3,%.17g,%.17g\nlearned_error,%.17g\nreached,0\n", e, exp(-e), e
}'
