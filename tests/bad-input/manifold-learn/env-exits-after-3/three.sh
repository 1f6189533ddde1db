# Answers three trajectories with a valid outcome table (o = 0.1, 0.2, 0.3:
# never the target o = 1, and changing, so the learner keeps asking), then
# exits: without the exit the run would end after --max-rollouts 10 with status 0.
n=0
while IFS= read -r line; do
  [ -n "$line" ] && continue
  n=$((n + 1))
  [ "$n" -gt 1 ] || echo o
  echo "0.$n"
  [ "$n" -lt 3 ] || exit 0
done
