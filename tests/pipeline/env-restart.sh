#!/bin/sh
# --env-restart: an environment that is killed (SIGKILL) after every second
# roll-out is started again and the roll-out repeated; the learners then give
# the same bytes as with an environment that never fails. Without the option
# (or with too few restarts) the failure is the error: exit 1, one line.
set -eu
. "$DMPTK_SOURCE/tests/pipeline/lib.sh"
scratch_with_db throw-db
fail=0
dies='throw-sim | { sed -u 4q; kill -9 $$; }'
manifold-learn -q --db db --basis 10 --target x=2.5,y=0.25 --env throw-sim -o start.dmp
for learner in power cmaes; do
  power-learn -q --method $learner --precision 1e-4 --target x=2.5,y=0.25 --max-rollouts 12 --env throw-sim -o plain.dmp < start.dmp
  power-learn --method $learner --precision 1e-4 --target x=2.5,y=0.25 --max-rollouts 12 --env "$dies" --env-restart 1 \
    --env-timeout 10 --log restarted.log -o restarted.dmp < start.dmp 2> err
  restarts=$(grep -c 'starting it again' err)
  if cmp -s plain.dmp restarted.dmp && [ "$restarts" = 5 ] && [ "$(grep -c '^[0-9]' restarted.log)" = 12 ]; then
    echo "ok: power-learn --method $learner survived $restarts kills, same result"
  else
    echo "FAIL: power-learn --method $learner with --env-restart ($restarts restarts)"; cat err; fail=1
  fi
  rm -f restarted.log
done
manifold-learn -q --db db --target x=2.9,y=0.3 --precision 1e-4 --max-rollouts 9 --env throw-sim -o plain.dmp
manifold-learn --db db --target x=2.9,y=0.3 --precision 1e-4 --max-rollouts 9 --env "$dies" --env-restart 2 -o restarted.dmp 2> err
n=$(sed -n 's/^# rollouts=//p' plain.dmp)  # killed before roll-outs 3, 5, ...
if cmp -s plain.dmp restarted.dmp && [ "$(grep -c 'starting it again' err)" = $(((n - 1) / 2)) ]; then
  echo "ok: manifold-learn survived $(((n - 1) / 2)) kills in $n roll-outs, same result"
else echo "FAIL: manifold-learn with --env-restart"; cat err; fail=1; fi
# Without restarts: the error, one line, exit 1, and no output file.
status=0
power-learn -q --precision 1e-4 --target x=2.5,y=0.25 --max-rollouts 12 --env "$dies" -o none.dmp < start.dmp 2> err || status=$?
if [ "$status" = 1 ] && [ "$(wc -l < err)" = 1 ] && grep -q 'killed by signal 9' err && [ ! -e none.dmp ]; then echo "ok: without --env-restart: $(cat err)"
else echo "FAIL: without --env-restart: status $status"; cat err; fail=1; fi
exit $fail
