# A header of one column, rows of two values.
while IFS= read -r line; do
  [ -n "$line" ] && continue
  [ -n "${header:-}" ] || { echo o; header=1; }
  echo 1,2
done
