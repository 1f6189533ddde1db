# A NaN outcome.
while IFS= read -r line; do
  [ -n "$line" ] && continue
  [ -n "${header:-}" ] || { echo o; header=1; }
  echo nan
done
