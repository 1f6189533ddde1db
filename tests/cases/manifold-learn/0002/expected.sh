# sh expected.sh > expout: eq. (14) with alpha = 2 on o(s) = s/2 + 1/4.
awk 'BEGIN {
  s = 0.625; o = s / 2 + 0.25; e = 0.625 - o
  printf "1,%.17g,%.17g,%.17g,%.17g\n", s, o, e, exp(-e)
  s += 2 * e; o = s / 2 + 0.25; e = 0.625 - o
  printf "2,%.17g,%.17g,%.17g,%.17g\n", s, o, e, exp(-e)
  printf "learned_error,%.17g\nreached,1\nrollouts,2\nupdates,1\nquery,%.17g\n", e, s
}'
