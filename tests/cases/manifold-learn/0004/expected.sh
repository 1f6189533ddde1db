# sh expected.sh > expout: the secant method (Broyden, 1-D) on o(s) = s/2 + 1/4.
awk 'function o(s) { return s / 2 + 0.25 }
BEGIN {
  t = 0.625; s = t; j = 1
  for (m = 1; m <= 3; m++) {
    e = t - o(s); if (e < 0) e = -e
    printf "%d,%.17g,%.17g,%.17g,%.17g\n", m, s, o(s), e, exp(-e)
    if (m == 3) break
    n = s + (t - o(s)) / j
    j += (o(n) - o(s) - j * (n - s)) / (n - s)
    s = n
  }
  printf "learned_error,%.17g\nreached,1\nrollouts,3\nupdates,2\nquery,%.17g\n", e, s
}'
