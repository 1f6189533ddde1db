#!/bin/sh
# kill -9 of dmp-db add at random instants, 200 times: the database always
# passes dmp-db check, and every add that returned 0 (and printed its id) is
# still listed. The kills land anywhere from the start to after the index
# rename: delays uniform from 0 to 1.2 times the time of one whole add.
# The delay only decides where a kill lands, never the verdict: whatever it is
# (even 0, or longer than the add on a loaded machine), an add either completes
# (status 0, its id reported) or is killed (137), and the assertions (check
# passes, reported ids listed) must hold in either case. How many adds were
# killed or completed is printed for information only, never asserted.
set -eu
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cd "$scratch"
dmp-db init db --query x,y
throw-sim --plan 2,0 -q > example.csv
: > added.txt
start=$(date +%s%N)
dmp-db add db --query -1,0.5 example.csv > id.txt
span=$(( ($(date +%s%N) - start) / 1000 ))   # microseconds
cat id.txt > added.txt
i=0 killed=0 completed=0
while [ $i -lt 200 ]; do
  delay=$(awk -v s=$i -v span=$span 'BEGIN { srand(s); printf "%.6f", rand() * 1.2 * span / 1e6 }')
  dmp-db add db --query "$i,0.5" example.csv > id.txt 2> err.txt &
  pid=$!
  sleep "$delay"
  kill -9 $pid 2> /dev/null || true
  status=0
  wait $pid 2> /dev/null || status=$?
  if [ $status -eq 0 ]; then
    completed=$((completed + 1)); cat id.txt >> added.txt
  elif [ $status -eq 137 ]; then
    killed=$((killed + 1))
  else
    echo "FAIL: dmp-db add exited with $status: $(cat err.txt)"; exit 1
  fi
  dmp-db check -q db || { echo "FAIL: check rejects the database after kill $i"; exit 1; }
  i=$((i + 1))
done
# Every id an add reported is listed (and its example loads: check passed).
dmp-db list db | grep -v '^#' | tail -n +2 | cut -d, -f1 | grep . | sort > listed.txt
sort added.txt > reported.txt
missing=$(comm -23 reported.txt listed.txt | wc -l)
echo "one add: $span us; $killed adds killed, $completed completed and reported their id, $(wc -l < listed.txt) examples listed, $missing lost"
test "$missing" -eq 0
