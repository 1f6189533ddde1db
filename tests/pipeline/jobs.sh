#!/bin/sh
# --jobs: N copies of a noisy environment (throw-sim --repeatability, which draws each
# roll-out's noise from --seed and the roll-out's number) make the independent roll-outs at once;
# the result and the log are the same bytes for N = 1, 2 and 8, for fd's probes, CMA-ES's
# generations and PoWER's --batch. A copy killed mid-run is restarted under --env-restart with
# the same result; a --jobs run killed mid-run and resumed ends with the same bytes.
set -eu
. "$DMPTK_SOURCE/tests/pipeline/lib.sh"
scratch_with_db throw-db
fail=0
noisy='throw-sim --repeatability 0.002 --seed 5'
ok() { echo "ok: $*"; }
bad() { echo "FAIL: $*"; fail=1; }
manifold-learn -q --db db --basis 10 --target x=2.5,y=0.25 --env throw-sim -o start.dmp
fd() { manifold-learn -q --db db --method fd --target x=2.9,y=0.3 --precision 1e-4 --max-rollouts 15 "$@"; }
cmaes() { power-learn -q --method cmaes --precision 1e-4 --target x=2.5,y=0.25 --max-rollouts 20 "$@" < start.dmp; }
power() { power-learn -q --batch 4 --precision 1e-4 --target x=2.5,y=0.25 --max-rollouts 14 "$@" < start.dmp; }
for jobs in 1 2 8; do
  for m in fd cmaes power; do $m --env "$noisy" --jobs $jobs --log $m-$jobs.log -o $m-$jobs.dmp; done
done
for m in fd cmaes power; do
  # The log in roll-out order, 1, 2, ...
  if awk -F, '/^[0-9]/ { if ($1 != ++n) bad = 1 } END { exit bad || n == 0 }' $m-8.log; then
    ok "$m: the --jobs 8 log is in roll-out order ($(grep -c '^[0-9]' $m-8.log) roll-outs)"
  else bad "$m: the --jobs 8 log is not in roll-out order"; fi
  for jobs in 2 8; do
    if cmp -s $m-1.dmp $m-$jobs.dmp && cmp -s $m-1.log $m-$jobs.log; then ok "$m: --jobs $jobs gives the bytes of --jobs 1"
    else bad "$m: --jobs $jobs differs from --jobs 1"; fi
  done
done
# Reached in the middle of a CMA-ES generation with --jobs 8: the roll-outs begun beside the one
# that reached it are not the run's (the result, the log and the counts are those of --jobs 1),
# and a warning says which ran.
for jobs in 1 8; do
  power-learn --method cmaes --precision 0.03 --target x=2.55,y=0.27 --max-rollouts 60 \
    --env "$noisy" --jobs $jobs --log early-$jobs.log -o early-$jobs.dmp < start.dmp 2> early-$jobs.err
done
last=$(grep -c '^[0-9]' early-1.log)
if cmp -s early-1.dmp early-8.dmp && cmp -s early-1.log early-8.log && grep -q 'reached="*1' early-1.dmp \
   && ! grep -q 'neither counted' early-1.err \
   && grep -q "begun beside roll-out $last that ended the run, ran but .* neither counted nor logged" early-8.err
then ok "cmaes reached at roll-out $last mid-generation: --jobs 8 the bytes of --jobs 1, and says what it discarded"
else bad "cmaes reached mid-generation with --jobs 8"; cat early-1.err early-8.err; fi
# The noise is there: another seed is another run.
cmaes --env 'throw-sim --repeatability 0.002 --seed 6' --jobs 2 --log other.log -o other.dmp
if ! cmp -s cmaes-1.log other.log; then ok "another seed gives another log"; else bad "the seed changes nothing"; fi
# Every copy is killed after its second roll-out and started again (the roll-out repeated).
dies="$noisy | { sed -u 4q; kill -9 \$\$; }"
for m in fd cmaes; do
  $m --env "$dies" --env-restart 1 --env-timeout 60 --jobs 2 -o $m-restarted.dmp 2> err || true
  sed -i '/starting it again/d' err
  if cmp -s $m-1.dmp $m-restarted.dmp && [ ! -s err ]; then ok "$m --jobs 2: its copies killed and restarted, the same result"
  else bad "$m --jobs 2 with --env-restart"; cat err; fi
done
# Killed at a chosen point: the copy that is sent roll-out $stop or later never answers (and
# says so in `blocked`); every batch before that one is logged by then. Resumed, the same bytes.
stop=$(($(grep -c "^[0-9]" cmaes-1.log) - 1))
cat > stall.sh <<'SH'
blocking=
while IFS= read -r line; do
  case $line in "# rollout="*) [ "${line#*=}" -ge "$1" ] && blocking=1 ;; esac
  if [ -n "$blocking" ]; then [ -e blocked ] || : > blocked; continue; fi
  printf '%s\n' "$line"
done | throw-sim --repeatability 0.002 --seed 5
SH
power-learn -q --method cmaes --precision 1e-4 --target x=2.5,y=0.25 --max-rollouts 20 \
  --env "sh stall.sh $stop 2> /dev/null" --env-timeout 600 --jobs 2 --log part.log -o part.dmp < start.dmp &
pid=$!
if wait_for 60 "the learner to send roll-out $stop (file blocked)" test -e blocked; then
  kill -9 $pid
  wait $pid || true
  rows=$(grep -c '^[0-9]' part.log)
  cmaes --env "$noisy" --jobs 8 --resume part.log -o part.dmp
  if [ "$rows" -lt "$stop" ] && cmp -s cmaes-1.dmp part.dmp && cmp -s cmaes-1.log part.log; then
    ok "cmaes --jobs 2 killed after $rows logged roll-outs, resumed with --jobs 8: the same bytes"
  else bad "cmaes killed after $rows roll-outs and resumed differs"; fi
else
  kill -9 $pid 2> /dev/null || true
  bad "the run to be killed never sent roll-out $stop"
fi
exit $fail
