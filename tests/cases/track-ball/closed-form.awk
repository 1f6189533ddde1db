# The closed-form side of the track-ball golden cases (NNNN/expected.sh runs
# it): independent of track-ball. Parameters (awk -v):
#   what=input      write the observations (the case's input), else its expout
#   missing="K ..." the frames left out of the flight (default none)
#   outlier="K DX DY DZ"  frame K displaced by (DX, DY, DZ) m (default none)
#   losses="L ..."  one fit per loss (huber, none, cauchy), in the order of the
#                   case's cmd lines, each written once per plane
#   planes="H ..."  the landing planes z = H of each fit's tables (default 0)
# The loss scale is track-ball's default --loss-scale, a = 0.01 m.
# A known flight and its closed-form fits (track-ball's model without drag):
#   p(t) = p0 + v0 s - g/2 s^2 z,  s = t - t0,  t0 = the first observation's time.
# Truth: p0 = (0.2, -0.1, 1.6) m and v0 = (2.5, 0.8, 1.2) m/s at t = 0.25 s,
# frames at t = 0.25 + k / 50 up to the landing on the floor.
function truth_init() {
  g = 9.80665; T0 = 0.25
  P[1] = 0.2; P[2] = -0.1; P[3] = 1.6; W[1] = 2.5; W[2] = 0.8; W[3] = 1.2
  TL = (W[3] + sqrt(W[3] * W[3] + 2 * g * P[3])) / g  # flight time to the floor from T0
}
function truth(t, k,    s) { s = t - T0; return P[k] + W[k] * s - (k == 3 ? g / 2 * s * s : 0) }
# observe(skip, OUT, DX, DY, DZ): fills n, tt[], ob[i, k]: the frames not listed in
# skip (" k1 k2 ... "), the frame OUT displaced by (DX, DY, DZ).
function observe(skip, out, dx, dy, dz,    k, t, c) {
  truth_init(); n = 0
  for (k = 0; 0.25 + k / 50 <= T0 + TL; k++) {
    if (index(skip, " " k " ")) continue
    t = 0.25 + k / 50; n++; tt[n] = t
    for (c = 1; c <= 3; c++) ob[n, c] = truth(t, c)
    if (k == out) { ob[n, 1] += dx; ob[n, 2] += dy; ob[n, 3] += dz }
  }
}
function print_observations(    i) {
  print "# kind=observations"; print "t,x,y,z"
  for (i = 1; i <= n; i++) printf "%.17g,%.17g,%.17g,%.17g\n", tt[i], ob[i, 1], ob[i, 2], ob[i, 3]
}
# fit(loss, a): the M-estimate of (p0, v0) at t0 = tt[1] by iteratively reweighted
# least squares, whose fixed point is the stationary point of sum rho(|r_i|^2):
# weights rho'(|r|^2) = 1 (none); 1, or a/|r| beyond a (huber); 1/(1 + |r|^2/a^2)
# (cauchy). Each axis is then a 2x2 weighted least-squares problem in (p, v).
# Sets FP[k], FV[k].
function fit(loss, a,    it, i, k, s, w, r, S0, S1, S2, B0, B1, det, e, y) {
  for (k = 1; k <= 3; k++) { FP[k] = truth(tt[1], k); FV[k] = W[k] - (k == 3 ? g * (tt[1] - T0) : 0) }
  for (it = 0; it < 500; it++) {
    for (i = 1; i <= n; i++) { r = 0; for (k = 1; k <= 3; k++) { e = model(i, k) - ob[i, k]; r += e * e }; R[i] = sqrt(r) }
    for (k = 1; k <= 3; k++) {
      S0 = S1 = S2 = B0 = B1 = 0
      for (i = 1; i <= n; i++) {
        s = tt[i] - tt[1]
        if (loss == "none") w = 1
        else if (loss == "huber") w = R[i] <= a ? 1 : a / R[i]
        else w = 1 / (1 + R[i] * R[i] / (a * a))
        y = ob[i, k] + (k == 3 ? g / 2 * s * s : 0)
        S0 += w; S1 += w * s; S2 += w * s * s; B0 += w * y; B1 += w * y * s
      }
      det = S0 * S2 - S1 * S1
      NP[k] = (B0 * S2 - B1 * S1) / det; NV[k] = (S0 * B1 - S1 * B0) / det
    }
    for (k = 1; k <= 3; k++) { FP[k] = NP[k]; FV[k] = NV[k] }
  }
}
function model(i, k,    s) { s = tt[i] - tt[1]; return FP[k] + FV[k] * s - (k == 3 ? g / 2 * s * s : 0) }
# The outcome row of the fit: landing on z = h (or the apex when the plane is
# above it: landed 0, T = vz / g, angle 0), residual RMS and count of the
# inliers (|r| <= 3 a).
function outcome(h, a,    T, d, i, k, e, r, m, sum, landed, angle) {
  d = FV[3] * FV[3] + 2 * g * (FP[3] - h)
  if (d >= 0) { T = (FV[3] + sqrt(d)) / g; landed = 1; angle = atan2(FV[3] - g * T, sqrt(FV[1] ^ 2 + FV[2] ^ 2)) }
  else { T = FV[3] / g; if (T < 0) T = 0; landed = 0; angle = 0 }
  m = 0; sum = 0
  for (i = 1; i <= n; i++) {
    r = 0; for (k = 1; k <= 3; k++) { e = model(i, k) - ob[i, k]; r += e * e }; r = sqrt(r)
    if (r <= 3 * a) { m++; sum += r * r }
  }
  printf "%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%d\n", landed, FP[1] + FV[1] * T, FP[2] + FV[2] * T, angle, T, tt[1] + T, m ? sqrt(sum / m) : 0, m, n
}
function header() {
  print "# kind=throw-outcome"
  print "landed,x,y,angle,t_flight,t_land,residual,inliers,observations"
}
function end_table() { print "" }  # the blank line that ends each table of the output
BEGIN {
  a = 0.01
  no = split(outlier, O, " ")
  if (no == 0) { O[1] = -1; O[2] = O[3] = O[4] = 0 }
  else if (no != 4) { print "closed-form.awk: outlier=\"K DX DY DZ\", not \"" outlier "\"" > "/dev/stderr"; exit 2 }
  observe(" " missing " ", O[1], O[2], O[3], O[4])
  if (what == "input") { print_observations(); exit }
  if (planes == "") planes = "0"
  nl = split(losses, L, " "); nh = split(planes, H, " ")
  if (nl == 0) { print "closed-form.awk: no losses=" > "/dev/stderr"; exit 2 }
  for (li = 1; li <= nl; li++)
    if (L[li] != "huber" && L[li] != "none" && L[li] != "cauchy") { print "closed-form.awk: unknown loss " L[li] > "/dev/stderr"; exit 2 }
  for (li = 1; li <= nl; li++) {
    fit(L[li], a)
    for (hi = 1; hi <= nh; hi++) { header(); outcome(H[hi], a); end_table() }
  }
}
