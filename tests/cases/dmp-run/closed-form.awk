# The critically damped DMP with zero forcing in closed form (a file outside a
# numbered directory is not a case; the expected.sh of the numbered cases use it):
# alpha_z = 48, beta_z = 12 (alpha_z = 2 sqrt(alpha_z beta_z)), so with
# omega = alpha_z / (2 tau) and d = y0 - g,
#   y(t)   = g + d (1 + omega t) exp(-omega t)
#   yd(t)  = -d omega^2 t exp(-omega t)
#   ydd(t) = d omega^2 (omega t - 1) exp(-omega t)
# sampled at t = i dt for i = 0 .. rows - 1.
# Usage: awk -f closed-form.awk -v tau=T -v y0=A -v g=B -v dt=DT -v rows=R [-v derivatives=1] [-v meta=LINE]
BEGIN {
  omega = 48 / (2 * tau); d = y0 - g
  print "# kind=trajectory"
  if (meta != "") print meta
  print derivatives ? "t,x,yd.x,ydd.x" : "t,x"
  for (i = 0; i < rows; i++) {
    t = i * dt; e = exp(-omega * t)
    if (derivatives) printf "%.17g,%.17g,%.17g,%.17g\n", t, g + d * (1 + omega * t) * e, -d * omega * omega * t * e, d * omega * omega * (omega * t - 1) * e
    else printf "%.17g,%.17g\n", t, g + d * (1 + omega * t) * e
  }
  print ""
}
