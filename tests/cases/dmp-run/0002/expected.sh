#!/bin/sh
# Writes expout from the closed form in ../closed-form.awk (sh expected.sh > expout):
# independent of dmp-run.
# The input of 0001 with --tau 1.0 and --dt 0.02: the same values at twice the times, 51 samples.
awk -f "$(dirname "$0")/../closed-form.awk" -v tau=1 -v y0=0.2 -v g=1.2 -v dt=0.02 -v rows=51
