# An environment that answers NaN for every outcome.
while IFS= read -r line; do
  [ -n "$line" ] && continue
  [ -n "${header:-}" ] || { echo x1,x2; header=1; }
  echo nan,nan
done
