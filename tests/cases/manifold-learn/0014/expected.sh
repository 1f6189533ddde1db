# sh expected.sh > expout: the weighted secant step; error = |m - 5/8| (w_n = 0).
awk 'function row(k, s) { m = s / 2 + 0.25; e = 0.625 - m; if (e < 0) e = -e; printf "%d,%.17g,%.17g,%.17g,%.17g,%.17g\n", k, s, m, s, e, exp(-e) }
BEGIN { row(1, 0.5); row(2, 0.5625); row(3, 0.75)
  printf "learned_error,%.17g\nreached,1\nrollouts,3\nupdates,1\nquery,0.75\n", e }'
