#!/bin/sh
# A learning run killed with kill -9 and resumed with --resume ends with
# exactly the same result (bytes) as an uninterrupted run; so does one whose
# log was cut in the middle of a line.
#
# The kill lands at a chosen point, whatever the machine's load: the
# environment of the run to be killed answers the first $half roll-outs and
# then never answers (it swallows the next trajectory and says so in the file
# `blocked`). The learner writes a roll-out's log row before it sends the next
# trajectory, so once `blocked` exists the log holds exactly $half rows and the
# learner is waiting; only then is it killed.
set -eu
. "$DMPTK_SOURCE/tests/pipeline/lib.sh"
scratch_with_db throw-db
learn() { manifold-learn -q --db db --target x=2.9,y=0.35 --method fd --precision 0.002 "$@"; }
learn --env throw-sim --log whole.log -o whole.dmp
total=$(grep -c '^[0-9]' whole.log)
half=$((total / 2))
[ "$half" -ge 1 ] || { echo "FAIL: the whole run made $total roll-outs: too few to kill one in the middle"; exit 1; }
# Forwards the first N tables (each ends with a blank line) to throw-sim; from
# the first line of table N+1 on it forwards nothing and marks `blocked`.
cat > stall.sh <<'SH'
n=0
while IFS= read -r line; do
  if [ "$n" -ge "$1" ]; then [ -e blocked ] || : > blocked; continue; fi
  printf '%s\n' "$line"
  [ -z "$line" ] && n=$((n + 1))
done | throw-sim
SH
# (manifold-learn itself in the background, not the function: $! must be its pid)
manifold-learn -q --db db --target x=2.9,y=0.35 --method fd --precision 0.002 \
  --env "sh stall.sh $half" --env-timeout 600 --log part.log -o part.dmp &
pid=$!
if ! wait_for 60 "the learner to send roll-out $((half + 1)) (file blocked)" test -e blocked; then
  kill -9 $pid 2> /dev/null || true
  echo "FAIL: the run to be killed never reached roll-out $((half + 1))"; exit 1
fi
kill -9 $pid
status=0
wait $pid || status=$?
done_before=$(grep -c '^[0-9]' part.log || true)
if [ "$status" -ne 137 ] || [ "$done_before" -ne "$half" ]; then
  echo "FAIL: the run to be killed: status $status (expected 137), $done_before roll-outs logged (expected $half)"; exit 1
fi
test ! -e part.dmp
learn --env throw-sim --resume part.log -o part.dmp
cmp whole.dmp part.dmp
cmp whole.log part.log
# A log cut in the middle of a line: the partial row is dropped and redone.
head -c $(( $(wc -c < whole.log) * 2 / 3 )) whole.log > cut.log
learn --env throw-sim --resume cut.log -o cut.dmp
cmp whole.dmp cut.dmp
cmp whole.log cut.log
echo "$total roll-outs; killed while waiting for roll-out $((half + 1)) with $done_before logged; resumed runs end identically"
