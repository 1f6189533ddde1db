# sh expected.sh > expout: eq. (14), alpha = 2, per named component.
awk 'BEGIN {
  print "rollout,p.x,p.y,t,y,x,error,reward"
  qx = 0.625; qy = 0.375
  for (m = 1; m <= 2; m++) {
    ox = qx / 2 + 0.25; oy = qy / 2 + 0.125; e = sqrt((ox - 0.625) ^ 2 + (oy - 0.375) ^ 2)
    printf "%d,%.17g,%.17g,9,%.17g,%.17g,%.17g,%.17g\n", m, qx, qy, oy, ox, e, exp(-e)
    if (m == 1) { qx += 2 * (0.625 - ox); qy += 2 * (0.375 - oy) }
  }
  printf "learned_error,%.17g\nreached,1\nrollouts,2\nupdates,1\nquery,%.17g,%.17g\n", e, qx, qy
}'
