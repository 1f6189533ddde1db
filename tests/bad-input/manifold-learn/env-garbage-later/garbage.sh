# Two valid answers (o = 0, not the target), then garbage.
n=0
while IFS= read -r line; do
  [ -n "$line" ] && continue
  n=$((n + 1))
  [ "$n" -gt 1 ] || echo o
  if [ "$n" -le 2 ]; then echo 0; else echo "Segmentation fault"; fi
done
