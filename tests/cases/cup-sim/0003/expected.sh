#!/bin/sh
# Writes expout from the closed form (sh expected.sh > expout): independent of cup-sim.
awk '
function s(u) { if (u < 0) u = 0; if (u > 1) u = 1; return u ^ 3 * (10 - 15 * u + 6 * u * u) }
BEGIN {
  split("short long", name, " "); split("0.16 0.22", back, " "); split("0 0.1 0.25 0.4 0.55 1.6", T, " ")
  for (k = 1; k <= 2; k++) {
    b = back[k]
    print "# kind=trajectory"
    printf "# the %s demonstration swing of cup-sim(1): back %s m\n", name[k], b
    print "t,x,z"
    for (i = 1; i <= 6; i++) { t = T[i]; printf "%.17g,%.17g,%.17g\n", t, -b * s(t / 0.25) + (b + 0.2) * s((t - 0.25) / 0.3), 0.3 * s((t - 0.25) / 0.3) }
    print "rows=801"
  }
}
'
