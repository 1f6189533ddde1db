#!/bin/sh
# Writes expout from the closed form (sh expected.sh > expout): independent of cup-sim.
awk '
BEGIN {
  split("0.37 0.3", L, " ")
  for (k = 1; k <= 2; k++) {
    print "# kind=cup-outcome"; print "caught,miss,closest,time"
    for (j = 1; j <= 2; j++) printf "0,%.17g,%.17g,1\n", -(0.108 + L[k]) - 0.025, 0.108 + L[k] - 0.05
    print ""
  }
}
'
