#!/bin/sh
# Writes expout from the closed form in ../closed-form.awk (sh expected.sh > expout):
# independent of throw-sim.
awk -f "$(dirname "$0")/../closed-form.awk" -f - <<'EOF'
BEGIN {
  header()
  split("0.5 0.25", F, " ")
  for (k = 1; k <= 2; k++) { tr = 0.4 * F[k]; hand(-0.9 + 3 * tr, 3); outcome(HX, 0, HZ, HVX, 0, HVZ, tr, 0, 0.3 - 0.2, 3 - 2.5) }
  end_table()
}
EOF
