# The closed form of the throw-sim golden cases: functions for NNNN/expected.sh,
# which appends its case's BEGIN block (awk -f ../closed-form.awk -f -):
# independent of throw-sim.
# The outcome row of throw-sim from the release state, in closed form (no drag):
# the ball leaves p with velocity v at t_r; it crosses the plane z = h at
#   T = (vz + sqrt(vz^2 + 2 g (pz - h))) / g
# (the later root of pz + vz T - g T^2 / 2 = h), at p + v T, with the inclination
# atan2(vz - g T, |v_xy|). If the plane is above the apex (vz^2 + 2 g (pz - h) < 0)
# the row holds the apex: landed 0, T = vz / g, angle 0.
function outcome(px, py, pz, vx, vy, vz, tr, h, lp, lv,    g, d, T, landed, angle) {
  g = 9.80665
  d = vz * vz + 2 * g * (pz - h)
  if (d >= 0) { T = (vz + sqrt(d)) / g; landed = 1; angle = atan2(vz - g * T, sqrt(vx * vx + vy * vy)) }
  else { T = vz / g; if (T < 0) T = 0; landed = 0; angle = 0 }
  printf "%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
    landed, px + vx * T, py + vy * T, angle, T, tr + T, tr, px, py, pz, vx, vy, vz, lp, lv
}
function header() {
  print "# kind=throw-outcome"
  print "landed,x,y,angle,t_flight,t_land,t_release,release.x,release.y,release.z,release.vx,release.vy,release.vz,limit_position,limit_velocity"
}
function end_table() { print "" }  # the blank line that ends each table of the output
# hand(q, qd): the hand of arm1.urdf (one pitch joint 1 m up, the hand 0.5 m
# along its link; arm2.urdf's too at yaw 0) at pitch q rad turning at qd rad/s:
#   (HX, 0, HZ) = (0.5 sin q, 0, 1 + 0.5 cos q), (HVX, 0, HVZ) = 0.5 qd (cos q, 0, -sin q).
function hand(q, qd) { HX = 0.5 * sin(q); HZ = 1 + 0.5 * cos(q); HVX = 0.5 * qd * cos(q); HVZ = -0.5 * qd * sin(q) }
