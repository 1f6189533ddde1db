#!/bin/sh
# Writes expout from the closed form (sh expected.sh > expout): independent of cup-sim.
awk '
BEGIN {
  g = 9.80665; v = 0.5; h = v * v / (2 * g); L = 0.37
  print "# kind=cup-outcome"; print "caught,miss,closest,time"
  printf "0,%.17g,%.17g,1\n", -(0.108 + L) + h - 0.025, 0.108 + L - 0.05 - h
  printf "0,%.17g,%.17g,1\n", -(0.108 + L) + h - 0.025, sqrt((L + 0.058) ^ 2 - 0.058 * v * v / g)
  print ""
}
'
