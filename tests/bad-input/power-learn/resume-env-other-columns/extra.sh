# An environment with another outcome than the log's: x1,x2,extra.
while IFS= read -r line; do
  [ -n "$line" ] && continue
  [ -n "${header:-}" ] || { echo x1,x2,extra; header=1; }
  echo 1,1,0
done
