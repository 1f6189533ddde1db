#!/bin/sh
# manifold-learn on the shipped ball-in-a-cup database (the short and long
# demonstrations, a 1-D query): caught within 3 roll-outs with the 0.37 m
# string, within 7 with the paper's shortened 0.35 m string.
set -eu
. "$DMPTK_SOURCE/tests/pipeline/lib.sh"
scratch_with_db cup-db
fail=0
for case in "0.37 3" "0.35 7"; do
  set -- $case
  for method in secant fd; do
    manifold-learn -q --db db --target miss=0 --success caught --env "cup-sim --rope $1" --method $method -o out
    reached=$(sed -n 's/^# reached=//p' out) rollouts=$(sed -n 's/^# rollouts=//p' out)
    caught=$(dmp-run out | cup-sim --rope "$1" | grep . | tail -1 | cut -d, -f1)
    ok=$([ "$reached" = 1 ] && [ "$caught" = 1 ] && [ "$rollouts" -le "$2" ] && echo ok || echo FAIL)
    echo "$ok rope $1 m, $method: caught after $rollouts roll-outs (bar $2)"
    [ "$ok" = ok ] || fail=1
  done
done
exit $fail
