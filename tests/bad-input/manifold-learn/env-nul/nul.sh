# A row with a NUL byte inside its value: 1, NUL, 2.
while IFS= read -r line; do
  [ -n "$line" ] && continue
  [ -n "${header:-}" ] || { echo o; header=1; }
  printf "1\0002\n"
done
