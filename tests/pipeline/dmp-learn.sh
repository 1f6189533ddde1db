#!/bin/sh
# dmp-learn, the whole method (stages 1 -> 2 -> 3 -> 5) in one run:
# 1. a target the manifold holds (x = 2.7, y = 0.15): stage 2 reaches 0.01 m
#    and the run ends there: the log has no stage 3, the output is stage 2's
#    (manifold-learn's metadata), and the database gains the learned throw;
# 2. a target it does not hold (the same point, at an impact angle of -1.08
#    rad, steeper than the examples' throws there): stage 2 stalls (the
#    stall rule, dmp-learn(1)), stage 3 reaches 0.01 m and 1 degree, and the
#    learned throw, thrown again, lands there, where stage 5 tagged the new
#    example (not at the target's query);
# 3. run 2 killed with kill -9 (its process group: dmp-learn and the stage's
#    tool) while it waits for the answer to roll-out K + 1, K random in the
#    whole run (DMPTK_KILL_AT=K to repeat one), then resumed with --resume:
#    the log, the output and the database end byte-identical to run 2's.
# The kill lands at roll-out K whatever the load: the environment counts the
# trajectories it forwards across the stages (file `count`) and, from
# trajectory K + 1 on, forwards none and marks `blocked`; the learner logs a
# roll-out before it sends the next one, so the log then holds K rows.
set -eu
. "$DMPTK_SOURCE/tests/pipeline/lib.sh"
scratch_with_db throw-db
mv db base
# Each run in its own directory RUN, on RUN/db (the logs name the database).
fresh() { rm -rf "$1" && mkdir "$1" && cp -R base "$1/db"; }
examples() { dmp-db list "$1/db" | grep -c '^[0-9]'; }

# 1. Held by the manifold.
fresh held
(cd held && dmp-learn -q --db db --target x=2.7,y=0.15 --env throw-sim --log ../held.log -o ../held.dmp)
[ "$(sed -n 's/^# reached=//p' held.dmp)" = 1 ] || { echo "FAIL: the held target was not reached"; exit 1; }
grep -q '^# section=stage2$' held.log || { echo "FAIL: no stage 2 in the log"; exit 1; }
if grep -q '^# section=stage3$' held.log; then echo "FAIL: stage 3 ran on a held target"; exit 1; fi
grep -q '^# section=stage5$' held.log || { echo "FAIL: stage 5 is not in the log"; exit 1; }
[ "$(sed -n 's/^# stalled=//p' held.dmp)" = 0 ] || { echo "FAIL: the output is not stage 2's"; exit 1; }
[ "$(examples held)" = 5 ] || { echo "FAIL: the database did not gain the learned throw"; exit 1; }
dmp-db check held/db
held_rollouts=$(sed -n 's/^# rollouts=//p' held.dmp)

# 2. Not held: through stage 3.
learn() {  # learn RUN OPTION...: in RUN, on RUN/db
  cd "$1"
  shift
  dmp-learn -q --db db --generalization '--basis 10' --target x=2.7,y=0.15,angle=-1.08 \
    --weights angle=16 --tolerance x+y=0.01,angle=0.0174533 --power-rollouts 3000 \
    --stage2 '--env-timeout 600' \
    --stage3 '--reward-scale 0.002 --sigma w=0.05,g=0.01,tau=0.01 --env-timeout 600' "$@"
  cd "$scratch"
}
fresh whole
learn whole --env throw-sim --log ../whole.log -o ../whole.dmp
grep -q '^# section=stage3$' whole.log || { echo "FAIL: stage 3 did not run off the manifold"; exit 1; }
[ "$(sed -n 's/^# reached=//p' whole.dmp)" = 1 ] || { echo "FAIL: stage 3 did not reach the goal"; exit 1; }
dmp-run whole.dmp | throw-sim | awk -F, 'NR == 3 { p = sqrt(($2 - 2.7) ^ 2 + ($3 - 0.15) ^ 2); q = $4 + 1.08; q = q < 0 ? -q : q
  if (!(p <= 0.01 && q <= 0.0174533)) { print "FAIL: the learned throw lands " p " m off, angle " q " rad off"; exit 1 } }'
[ "$(examples whole)" = 5 ] || { echo "FAIL: the database did not gain the learned throw"; exit 1; }
# Stage 5 tagged the new example with where the learned throw lands (thrown again here), as a
# demonstration is tagged, not with the target's query 2.7,0.15.
landed=$(dmp-run whole.dmp | throw-sim | awk -F, 'NR == 3 { print $2 "," $3 }')
tag=$(dmp-db list whole/db | awk -F, '$1 == 5 { print $2 "," $3 }')
[ "$tag" = "$landed" ] || { echo "FAIL: the new example is tagged $tag, the throw lands at $landed"; exit 1; }
stage2=$(sed -n '/^# section=stage2$/,/^# section=stage3$/p' whole.log | grep -c '^[0-9]')
total=$(grep -c '^[0-9]' whole.log)

# 3. Killed at roll-out K, resumed.
k=${DMPTK_KILL_AT:-$(awk -v n="$total" 'BEGIN { srand(); print 1 + int(rand() * (n - 1)) }')}
echo "killing at roll-out $k of $total ($stage2 in stage 2)"
cat > stall.sh <<'SH'
n=$(cat "$2/count")
while IFS= read -r line; do
  if [ "$n" -ge "$1" ]; then [ -e "$2/blocked" ] || : > "$2/blocked"; continue; fi
  printf '%s\n' "$line"
  if [ -z "$line" ]; then n=$((n + 1)); echo "$n" > "$2/count"; fi
done | throw-sim
SH
echo 0 > count
fresh part
cd part
setsid sh -c 'exec "$@"' sh dmp-learn -q --db db --generalization '--basis 10' \
  --target x=2.7,y=0.15,angle=-1.08 --weights angle=16 --tolerance x+y=0.01,angle=0.0174533 \
  --power-rollouts 3000 --stage2 '--env-timeout 600' \
  --stage3 '--reward-scale 0.002 --sigma w=0.05,g=0.01,tau=0.01 --env-timeout 600' \
  --env "sh $scratch/stall.sh $k $scratch" --log ../part.log -o ../part.dmp &
pid=$!
cd "$scratch"
if ! wait_for 120 "the learner to send roll-out $((k + 1)) (file blocked)" test -e blocked; then
  /bin/kill -s KILL -- "-$pid" 2> /dev/null || true
  echo "FAIL: the run to be killed never reached roll-out $((k + 1))"; exit 1
fi
/bin/kill -s KILL -- "-$pid"  # the process group: dmp-learn, its stage tool, the environment
status=0
wait "$pid" || status=$?
logged=$(grep -c '^[0-9]' part.log || true)
if [ "$status" -ne 137 ] || [ "$logged" -ne "$k" ]; then
  echo "FAIL: the killed run: status $status (expected 137), $logged roll-outs logged (expected $k)"; exit 1
fi
test ! -e part.dmp
[ "$(examples part)" = 4 ] || { echo "FAIL: the killed run added to the database"; exit 1; }
learn part --env throw-sim --resume ../part.log -o ../part.dmp
cmp whole.log part.log
cmp whole.dmp part.dmp
diff -r -x cache whole part
echo "held: stage 2 only, $held_rollouts roll-outs; not held: $stage2 roll-outs in stage 2, $((total - stage2)) in stage 3; killed at roll-out $k and resumed: the same log, output and database"
