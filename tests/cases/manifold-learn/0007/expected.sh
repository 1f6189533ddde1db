# sh expected.sh > expout: the fd step in closed form (reward inverse).
awk 'function row(m, s) { o = s / 2 + 0.25; e = 0.625 - o; if (e < 0) e = -e; printf "%d,%.17g,%.17g,%.17g,%.17g\n", m, s, o, e, 1 / (1 + e) }
BEGIN {
  row(1, 0.625); row(2, 0.645); row(3, 0.605)
  s = 0.625 + 0.0625 * (1.0625 ^ 2 - 0.01 ^ 2) / (1.0625 ^ 2 * 0.5); row(4, s)
  printf "learned_error,%.17g\nreached,1\nrollouts,4\nupdates,1\nquery,%.17g\n", e, s
}'
