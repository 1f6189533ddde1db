# An environment for the DOFs x1, x2 only: a trajectory with other columns
# (here x, z) ends it, silently, with status 3, before it answers.
while IFS= read -r line; do
  case $line in
    '#'*) ;;
    t,*) [ "$line" = t,x1,x2 ] || exit 3; header=1 ;;
    '') [ "${n:-}" ] || { echo x1,x2; n=1; }; printf '%s\n' "${last#*,}" ;;
    *) last=$line ;;
  esac
done
