#!/bin/sh
# Writes expout from the closed form in ../closed-form.awk (sh expected.sh > expout):
# independent of throw-sim.
awk -f "$(dirname "$0")/../closed-form.awk" -f - <<'EOF'
BEGIN {
  tr = 0.18; hand(-0.9 + 1.5 * tr + 2.5 * tr * tr, 1.5 + 5 * tr)
  header(); outcome(HX, 0, HZ, HVX, 0, HVZ, tr, 0, 0, 3.5 - 2.5); end_table()
}
EOF
