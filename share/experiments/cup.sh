#!/bin/sh
# Figs. 5 and 6: ball in a cup. The two demonstrations of data/cup-db (the
# too-short and the too-long swing, query s = 0 and 1) and the swing that
# manifold-learn learns between them (--target miss=0 --success caught,
# secant, from the default start s = 0.5) with the paper's 0.37 m string,
# and, for Fig. 6, also with the shortened 0.35 m string. Each swing is
# simulated by cup-sim --trace, which writes the ball's path. Writes
#   fig5.csv   swing (1 short, 2 long, 3 learned), t, cup.x, cup.z, ball.x,
#              ball.z: the paths of the cup's rim centre and of the ball,
#              every 5 ms, 0.37 m string; one block per swing, two blank
#              lines apart (gnuplot's index)
#   fig6.csv   swing (1 short, 2 long, 3 learned with 0.37 m, 4 learned
#              with 0.35 m), t, x, z: the cup trajectories, blocks as above
#   fig5.md    the rows of summary.md (outcomes and roll-outs)
# With WORLD=dynamic (lib.sh): the same in the 3-D MuJoCo cup, cup-sim
# --physics mujoco with data/cup-db-dynamic (query: the miss each
# demonstration reaches; s below is the fraction of the way from the short
# one to the long one), its trace's ball.y left out of fig5.csv.
# Usage: sh cup.sh BIN RESULTS DATA
set -eu
. "$(dirname "$0")/lib.sh"
setup "$@"
copy_db "$cup_db" db
cup_demos db
: > runs
for rope in 0.37 0.35; do
  for method in secant fd; do
    manifold-learn -q --db db --target miss=0 --success caught --env "$cup_sim --rope $rope" \
      --method "$method" --log "log-$rope-$method.csv" -o "learned-$rope-$method.dmp"
    echo "$rope $method $(meta reached "learned-$rope-$method.dmp") $(meta rollouts "learned-$rope-$method.dmp") $(meta query "learned-$rope-$method.dmp")" >> runs
  done
done
dmp-run learned-0.37-secant.dmp > learned.csv
dmp-run learned-0.35-secant.dmp > learned-0.35.csv
cat "$data/$cup_db/examples/1.csv" "$data/$cup_db/examples/2.csv" learned.csv |
  $cup_sim --trace trace.csv > outcomes.csv
$cup_sim --rope 0.35 learned-0.35.csv > outcome-0.35.csv
# The trace: one table per swing; relabel as blocks of one table.
awk -F, 'BEGIN { print "swing,t,cup.x,cup.z,ball.x,ball.z"; split("t cup.x cup.z ball.x ball.z", want, " ") }
  /^# kind=/ { s++; if (s > 1) printf "\n\n"; next }
  /^t,/ { for (c = 1; c <= NF; c++) col[$c] = c; next }
  /^#/ || !NF { next }
  { line = s; for (w = 1; w <= 5; w++) line = line "," $(col[want[w]]); print line }' trace.csv > fig5.csv
for f in "$data/$cup_db/examples/1.csv" "$data/$cup_db/examples/2.csv" learned.csv learned-0.35.csv; do
  echo "# kind=swing"; grep -v '^#' "$f" | grep .; echo
done | awk -F, 'BEGIN { print "swing,t,x,z" }
  /^# kind=swing/ { s++; if (s > 1) printf "\n\n"; next }
  /^t,/ { for (c = 1; c <= NF; c++) col[$c] = c; next }
  /^#/ || !NF { next }
  { print s "," $(col["t"]) "," $(col["x"]) "," $(col["z"]) }' > fig6.csv
o=$(rows outcomes.csv | awk -F, '{ printf "%s%s %+.3f m", (NR > 1 ? "; " : ""), ($1 == 1 ? "caught, miss" : "missed by"), $2 }')
o35=$(rows outcome-0.35.csv | awk -F, '{ printf "%s %+.3f m", ($1 == 1 ? "caught, miss" : "missed by"), $2 }')
case ${WORLD:-kinematic} in dynamic) mk=fig5-dynamic ;; *) mk=fig5 ;; esac
awk -v o="$o" -v o35="$o35" -v env="$cup_sim" -v mk="$mk" -v q0="$cup_q0" -v q1="$cup_q1" '
  { r[$1, $2] = $3; k[$1, $2] = $4; q[$1, $2] = ($5 - q0) / (q1 - q0) }
  function res(rope, m) { return (r[rope, m] == 1 ? "caught at roll-out " k[rope, m] : "NOT caught in " k[rope, m] " roll-outs") " (s = " sprintf("%.3f", q[rope, m]) ")" }
  END {
    split(o, p, "; ")
    printf "| Figs. 5, 6 (simulation, 0.37 m string) | \"Performing the search in only one dimension among the two demonstration trajectories, the algorithm quickly finds the appropriate trajectory\"; \"With properly selected demonstration trajectories, the robot learns the appropriate policy in only 2-3 roll-outs.\" | demonstrations: short %s, long %s (the signed miss: negative short, positive long); learned: secant %s, fd %s; the learned swing %s%s | `manifold-learn --db DB --target miss=0 --success caught --env %s` (`make %s`) |\n", \
      p[1], p[2], res("0.37", "secant"), res("0.37", "fd"), p[3], \
      (k["0.37", "secant"] == 1 ? ". Fewer roll-outs than the paper: the search starts at s = 0.5, the mean of the demonstrations, whose swing already catches" : ""), \
      (env == "cup-sim" ? env : "'"'"'" env "'"'"'"), mk
    printf "| Fig. 6 / 5, shortened string 0.35 m (simulation) | \"The algorithms succeeded to learn the appropriate action even in the case when we shortened the rope length from 0.37m to 0.35m.\" | secant %s, fd %s; learned swing %s | same, `--env '"'"'%s --rope 0.35'"'"'` |\n", \
      res("0.35", "secant"), res("0.35", "fd"), o35, env }' runs > fig5.md
publish fig5.csv fig6.csv fig5.md
