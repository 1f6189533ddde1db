# A valid header, then a word where the row should be.
while IFS= read -r line; do
  [ -n "$line" ] && continue
  [ -n "${header:-}" ] || { echo o; header=1; }
  echo ready
done
