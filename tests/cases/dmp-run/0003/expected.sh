#!/bin/sh
# Writes expout from the closed form in ../closed-form.awk (sh expected.sh > expout):
# independent of dmp-run.
# The input of 0001 with --goal x=-1, --dt 0.01 and --duration 2tau (1 s): 101 samples.
awk -f "$(dirname "$0")/../closed-form.awk" -v tau=0.5 -v y0=0.2 -v g=-1 -v dt=0.01 -v rows=101
