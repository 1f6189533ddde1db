#!/bin/sh
# Writes expout from the closed form in ../closed-form.awk (sh expected.sh > expout):
# independent of throw-sim.
awk -f "$(dirname "$0")/../closed-form.awk" -f - <<'EOF'
BEGIN {
  hand(-0.3, 3); split("0.6 0", Y, " ")
  for (k = 1; k <= 2; k++) {
    c = cos(Y[k]); s = sin(Y[k])
    header(); outcome(c * HX, s * HX, HZ, c * HVX, s * HVX, HVZ, 0.2, 0, 0.3 - 0.2, 3 - 2.5); end_table()
  }
}
EOF
