# The environment of the numbered cases (each cmd copies it in as env.sh; a
# file outside a numbered directory is not a case): a known function of the
# query, tabulated at the queries the learner must ask for. `points` is CSV: line 1 the outcome's
# header, then one line per query: its parameters, then the outcome's values.
# The query is read back from the trajectory: the examples of the case's
# database carry their own query as metadata (lin = s, or lx = x and ly = y),
# which generalization turns into a task parameter of the movement and dmp-run
# into the trajectory's metadata, within about 5e-3 of the query asked for.
# The answer is the outcome of the point within TOL of it in every parameter;
# any other query is an error (exit 1), so that a learner that asks for a
# query other than the expected one fails the case.
# Usage: sh env.sh TOL [N] -- with N, exit after N answers. Every trajectory
# received appends the query read from it to the file `seen`.
tol=$1 limit=${2:-} n=0 q=
while IFS= read -r line; do
  case $line in
    '# l'*=*) q=${q:+$q,}${line#*=} ;;
    '')
      n=$((n + 1))
      printf '%s\n' "$q" >> seen
      row=$(awk -F, -v q="$q" -v tol="$tol" 'NR > 1 {
          d = split(q, v, ","); ok = 1
          for (i = 1; i <= d; i++) { x = $i - v[i]; if (x < 0) x = -x; if (x > tol) ok = 0 }
          if (ok) { s = $(d + 1); for (i = d + 2; i <= NF; i++) s = s "," $i; print s; exit }
        }' points)
      [ -n "$row" ] || { echo "env.sh: no point near the query $q" >&2; exit 1; }
      [ "$n" -gt 1 ] || sed -n 1p points
      printf '%s\n' "$row"
      q=
      [ "$n" != "$limit" ] || exit 0 ;;
  esac
done
