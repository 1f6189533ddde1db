# A header of two columns, rows of one value.
while IFS= read -r line; do
  [ -n "$line" ] && continue
  [ -n "${header:-}" ] || { echo x1,x2; header=1; }
  echo 1
done
