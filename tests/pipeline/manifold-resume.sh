#!/bin/sh
# A learning run killed with kill -9 and resumed with --resume ends with
# exactly the same result (bytes) as an uninterrupted run; so does one whose
# log was cut in the middle of a line.
set -eu
. "$DMPTK_SOURCE/tests/pipeline/lib.sh"
scratch_with_db throw-db
run() { manifold-learn -q --db db --target x=2.9,y=0.35 --env "$1" --method fd --precision 0.002 "$@"; }
# A slow environment: each answer takes 30 ms longer, so a kill lands mid-run.
cat > slow.sh <<'SH'
while IFS= read -r line; do
  printf '%s\n' "$line"
  [ -z "$line" ] && sleep 0.03
done | throw-sim
SH
manifold-learn -q --db db --target x=2.9,y=0.35 --env throw-sim --method fd --precision 0.002 --log whole.log -o whole.dmp
total=$(grep -c '^[0-9]' whole.log)
manifold-learn -q --db db --target x=2.9,y=0.35 --env "sh slow.sh" --method fd --precision 0.002 --log part.log -o part.dmp &
pid=$!
sleep 0.5
kill -9 $pid 2> /dev/null || true
wait $pid 2> /dev/null || true
done_before=$(grep -c '^[0-9]' part.log || true)
manifold-learn -q --db db --target x=2.9,y=0.35 --env throw-sim --method fd --precision 0.002 --resume part.log -o part.dmp
cmp whole.dmp part.dmp
cmp whole.log part.log
# A log cut in the middle of a line: the partial row is dropped and redone.
head -c $(( $(wc -c < whole.log) * 2 / 3 )) whole.log > cut.log
manifold-learn -q --db db --target x=2.9,y=0.35 --env throw-sim --method fd --precision 0.002 --resume cut.log -o cut.dmp
cmp whole.dmp cut.dmp
cmp whole.log cut.log
echo "$total roll-outs; killed after $done_before logged; resumed runs end identically"
