# sh expected.sh > expout: the secant method with a measured start Jacobian.
awk 'function o(s) { return s / 2 + 0.25 }
function row(m, s) { e = 0.625 - o(s); if (e < 0) e = -e; printf "%d,%.17g,%.17g,%.17g,%.17g\n", m, s, o(s), e, exp(-e) }
BEGIN {
  print "rollout,p.s,m,error,reward"
  s = 0.5; row(1, s)
  p = s + 0.0625; row(2, p)
  j = (o(p) - o(s)) / (p - s)
  s += (0.625 - o(s)) / j; row(3, s)
  printf "learned_error,%.17g\nreached,1\nrollouts,3\nupdates,1\nquery,%.17g\n", e, s
}'
