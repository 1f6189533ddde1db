#!/bin/sh
# Writes expout from the closed form in ../closed-form.awk (sh expected.sh > expout):
# independent of throw-sim.
awk -f "$(dirname "$0")/../closed-form.awk" -f - <<'EOF'
BEGIN {
  g = 9.80665; hand(-0.3, 3); T = (HVZ + sqrt(HVZ * HVZ + 2 * g * HZ)) / g
  print "# kind=observations"; print "# rate=20"; print "t,x,y,z"
  for (k = 4; k / 20 <= 0.2 + T; k++) { s = k / 20 - 0.2; printf "%.17g,%.17g,0,%.17g\n", k / 20, HX + HVX * s, HZ + HVZ * s - g / 2 * s * s }
  end_table()
}
EOF
