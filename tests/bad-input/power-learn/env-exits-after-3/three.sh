# The final position, as env.sh, for three trajectories; then it exits.
n=0 last=
while IFS= read -r line; do
  case $line in
    '#'* | t,*) ;;
    '') n=$((n + 1)); [ $n -gt 1 ] || echo x1,x2; printf '%s\n' "${last#*,}"; [ $n -lt 3 ] || exit 0 ;;
    *) last=$line ;;
  esac
done
