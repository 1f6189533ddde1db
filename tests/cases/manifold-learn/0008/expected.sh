# sh expected.sh > expout: an overshoot, then a step of half the length.
awk 'function o(s) { return s <= 0.7 ? s / 2 + 0.25 : 0.6 + 3 * (s - 0.7) }
function row(m, s) { e = 0.625 - o(s); if (e < 0) e = -e; printf "%d,%.17g,%.17g,%.17g,%.17g\n", m, s, o(s), e, exp(-e) }
BEGIN {
  row(1, 0.625); row(2, 0.645); row(3, 0.605)
  s4 = 0.625 + 0.0625 * 0.02 / ((exp(0.01) - exp(-0.01)) / 2); row(4, s4)
  row(5, 0.645); row(6, 0.605)
  s7 = 0.625 + (s4 - 0.625) / 2; row(7, s7)
  printf "learned_error,%.17g\nreached,0\nrollouts,7\nupdates,2\nquery,%.17g\n", e, s7
}'
