# Prints a usage message on standard output instead of an outcome table.
while IFS= read -r line; do
  [ -n "$line" ] && continue
  echo "usage: robot-driver [-v] PORT"
done
