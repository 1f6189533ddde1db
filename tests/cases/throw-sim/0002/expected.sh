#!/bin/sh
# Writes expout from the closed form in ../closed-form.awk (sh expected.sh > expout):
# independent of throw-sim.
awk -f "$(dirname "$0")/../closed-form.awk" -f - <<'EOF'
BEGIN { header(); for (k = 1; k <= 2; k++) outcome(0, 0, 1.5, 1.5, 0, 0, 0.3, 0, 0.3 - 0.2, 3 - 2.5); end_table() }
EOF
