#!/bin/sh
# Writes expout from the closed form in ../closed-form.awk (sh expected.sh > expout):
# independent of throw-sim.
awk -f "$(dirname "$0")/../closed-form.awk" -f - <<'EOF'
BEGIN { hand(-0.3, 3); header(); outcome(HX, 0, HZ, HVX, 0, HVZ, 0.2, 3, 0.3 - 0.2, 3 - 2.5); end_table() }
EOF
