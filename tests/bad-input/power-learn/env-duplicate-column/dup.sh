# An environment whose header names the column x1 twice (x1,x1).
while IFS= read -r line; do
  [ -n "$line" ] && continue
  [ -n "${header:-}" ] || { echo x1,x1; header=1; }
  echo 5,1
done
