#!/bin/sh
# The observations (sh expected.sh input > input) and the expected output
# (sh expected.sh > expout), by ../closed-form.awk from the known flight:
# independent of track-ball.
awk -v what="${1:-expout}" -v outlier="17 0.3 -0.2 0.4" -v losses=cauchy \
  -f "$(dirname "$0")/../closed-form.awk"
