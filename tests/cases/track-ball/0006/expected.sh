#!/bin/sh
# The observations (sh expected.sh input > input) and the expected output
# (sh expected.sh > expout), by ../closed-form.awk from the known flight:
# independent of track-ball.
awk -v what="${1:-expout}" -v losses=huber -v planes="0.5 2" \
  -f "$(dirname "$0")/../closed-form.awk"
