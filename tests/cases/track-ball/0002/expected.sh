#!/bin/sh
# The observations (sh expected.sh input > input) and the expected output
# (sh expected.sh > expout), by ../closed-form.awk from the known flight:
# independent of track-ball.
awk -v what="${1:-expout}" -v missing="0 3 4 5 6 7 12 20 21 29" -v losses=huber \
  -f "$(dirname "$0")/../closed-form.awk"
