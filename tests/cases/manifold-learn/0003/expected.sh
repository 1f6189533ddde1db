# sh expected.sh > expout: eq. (14), alpha = 1, o(s) = s/2 + 1/4, each query
# clamped to [0, 1] (the hull of the example queries).
awk 'BEGIN {
  print "status 0"
  t = 0.8125; s = t; best = 1e9
  for (m = 1; m <= 5; m++) {
    if (s > 1) s = 1
    o = s / 2 + 0.25; e = t - o
    rows = rows sprintf("%d,%.17g,%.17g,%.17g,%.17g\n", m, s, o, e, exp(-e))
    if (e < best) { best = e; bq = s }
    s += e
  }
  printf "manifold-learn: NOT reached: error %.17g after 5 roll-outs (4 updates), q = %.17g\n", best, bq
  printf "%s", rows
  printf "learned_error,%.17g\nreached,0\nrollouts,5\nupdates,4\nquery,%.17g\n", best, bq
}'
