# Closed forms of a DMP with w = 0 (alpha_z = 48, beta_z = 12: omega_n = 24 / tau) for the
# orientation golden cases: a position x and an orientation q.hand that turns about the fixed
# axis a = (1, 2, 2) / 3 from q0 (0.3 rad about x) towards the goal angle `angle` (radians):
#   s(t) = 1 - (1 + w t) e^(-w t),  w = 24 / tau
#   x(t) = x0 + (gx - x0) s(t),     q(t) = exp(angle s(t) / 2 a) q0
# (about a fixed axis the orientation DMP is the position DMP of the angle: Ude et al. 2014).
# Variables: mode = demo (a demonstration with exact derivative columns; flip=K negates every
# Kth quaternion, as a tracker's sign jumps), dmp (the dmp row fitted to it, basis N), run (the
# roll-out of dmp-run, samples every dt; velocity=1 adds the derivative columns; the DMP that
# dmp=exact=1 writes, whose goals are exactly gx and angle, gives it);
# tau, dt, duration (of run; default tau), angle, x0, gx; positions=0 leaves out x; minjerk=1
# replaces s(t) by the minimum-jerk profile 10 u^3 - 15 u^4 + 6 u^5, u = t / tau (a start and
# an end at rest, not a DMP's movement).
function qmul(aw, ax, ay, az, bw, bx, by, bz) {
  Qw = aw * bw - ax * bx - ay * by - az * bz
  Qx = aw * bx + ax * bw + ay * bz - az * by
  Qy = aw * by - ax * bz + ay * bw + az * bx
  Qz = aw * bz + ax * by - ay * bx + az * bw
}
# q at angle th: in Qw..Qz
function orient(th) {
  qmul(cos(th / 2), sin(th / 2) * A[1], sin(th / 2) * A[2], sin(th / 2) * A[3],
       cos(0.15), sin(0.15), 0, 0)
}
function fmt(v) { return sprintf("%.17g", v) }
BEGIN {
  A[1] = 1 / 3; A[2] = 2 / 3; A[3] = 2 / 3
  if (positions == "") positions = 1
  w = 24 / tau
  if (duration == "") duration = tau
  rows = int(duration / dt + 1e-9) + 1
  if (mode == "demo" || mode == "run") {
    print "# kind=trajectory"
    header = "t"
    if (positions) {
      header = header ",x"
      if (mode == "demo" || velocity) header = header ",yd.x"
      if (mode == "demo") header = header ",ydd.x"
    }
    header = header ",q.hand.w,q.hand.x,q.hand.y,q.hand.z"
    if (mode == "demo" || velocity) header = header ",qd.hand.x,qd.hand.y,qd.hand.z"
    if (mode == "demo") header = header ",qdd.hand.x,qdd.hand.y,qdd.hand.z"
    print header
    for (i = 0; i < rows; i++) {
      t = i * dt
      e = exp(-w * t)
      s = 1 - (1 + w * t) * e
      sd = w * w * t * e
      sdd = w * w * (1 - w * t) * e
      if (minjerk) {
        u = t / tau
        s = u * u * u * (10 - 15 * u + 6 * u * u)
        sd = 30 * u * u * (1 - u) * (1 - u) / tau
        sdd = 60 * u * (1 - u) * (1 - 2 * u) / (tau * tau)
      }
      orient(angle * s)
      sign = (flip && i % flip == flip - 1) ? -1 : 1
      line = fmt(t)
      if (positions) {
        line = line "," fmt(x0 + (gx - x0) * s)
        if (mode == "demo" || velocity) line = line "," fmt((gx - x0) * sd)
        if (mode == "demo") line = line "," fmt((gx - x0) * sdd)
      }
      line = line "," fmt(sign * Qw) "," fmt(sign * Qx) "," fmt(sign * Qy) "," fmt(sign * Qz)
      if (mode == "demo" || velocity)
        for (k = 1; k <= 3; k++) line = line "," fmt(angle * sd * A[k])
      if (mode == "demo")
        for (k = 1; k <= 3; k++) line = line "," fmt(angle * sdd * A[k])
      print line
    }
    print ""
  } else {
    # The fit: tau = the duration, x0 and q0 the first samples, g and qg the last, w = 0.
    print "# kind=dmp"
    print "# alpha_z=48"
    print "# beta_z=12"
    print "# alpha_x=2"
    print "# basis=" basis
    print "# width_scale=1"
    print "# forcing_scale=none"
    print "# fit=traj"  # dmp-fit's default method
    print "# sample_dt=" sprintf("%.15g", tau / (rows - 1))
    T = (rows - 1) * dt
    sT = (exact || minjerk) ? 1 : 1 - (1 + w * T) * exp(-w * T)
    header = "tau"
    values = fmt(T)
    if (positions) {
      header = header ",y0.x,g.x"
      values = values "," fmt(x0) "," fmt(x0 + (gx - x0) * sT)
      for (k = 1; k <= basis; k++) { header = header ",w" k ".x"; values = values ",0" }
    }
    header = header ",q0.hand.w,q0.hand.x,q0.hand.y,q0.hand.z,qg.hand.w,qg.hand.x,qg.hand.y,qg.hand.z"
    orient(0)
    values = values "," fmt(Qw) "," fmt(Qx) "," fmt(Qy) "," fmt(Qz)
    orient(angle * sT)
    values = values "," fmt(Qw) "," fmt(Qx) "," fmt(Qy) "," fmt(Qz)
    split("x y z", axis, " ")
    for (j = 1; j <= 3; j++)
      for (k = 1; k <= basis; k++) { header = header ",qw" k ".hand." axis[j]; values = values ",0" }
    print header
    print values
    print ""
  }
}
