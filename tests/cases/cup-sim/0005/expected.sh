#!/bin/sh
# Writes expout from the closed form (sh expected.sh > expout): independent of cup-sim.
awk '
BEGIN {
  print "# kind=cup-outcome"; print "caught,miss,closest,time"; print "0,-0.503,0.428,1"; print ""
  print "# kind=cup-trace"; print "t,cup.x,cup.z,ball.x,ball.z"
  for (i = 1; i <= 200; i++) printf "%.17g,0.3,0.2,0.3,%.17g\n", i * 0.005, 0.2 - 0.478
  print ""
}
'
