#!/bin/sh
# Writes expout from the closed form in ../closed-form.awk (sh expected.sh > expout):
# independent of dmp-run.
# tau 0.5, y0 0.2, g 1.2 (input); --dt 0.01 from 0 to tau: 51 samples.
awk -f "$(dirname "$0")/../closed-form.awk" -v tau=0.5 -v y0=0.2 -v g=1.2 -v dt=0.01 -v rows=51
