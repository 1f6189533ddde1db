#!/bin/sh
# Writes expout from the closed form in ../closed-form.awk (sh expected.sh > expout):
# independent of dmp-run.
# Two rows, y0 = g (0 and 1, tau 1): constant trajectories, each with its release as metadata; --dt 0.25: 5 samples.
awk -f "$(dirname "$0")/../closed-form.awk" -v tau=1 -v y0=0 -v g=0 -v dt=0.25 -v rows=5 -v meta='# release=0.62'
awk -f "$(dirname "$0")/../closed-form.awk" -v tau=1 -v y0=1 -v g=1 -v dt=0.25 -v rows=5 -v meta='# release=0.5'
