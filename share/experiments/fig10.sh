#!/bin/sh
# Fig. 10: ball in a cup on the "real robot", 4 experiments, with the
# paper's 0.37 m string and the shortened 0.35 m one. cup-sim has no
# noise, seed or repeatability option (it is deterministic), so the four
# experiments cannot differ by noise: they differ by the start of the
# search instead, s0 = 0.2, 0.4, 0.6, 0.8 (manifold-learn --start; the
# query s blends the short swing, 0, and the long one, 1). Learned from a
# copy of data/cup-db by manifold-learn --target miss=0 --success caught,
# with --method secant (plotted) and fd. The error of a roll-out is |miss|,
# the ball's signed horizontal miss at the rim (cup-sim(1)). Writes
#   fig10.csv       rope, method, experiment, start, rollout, s, caught,
#                   miss, error: every roll-out
#   fig10-mean.csv  rope, method, rollout, mean and sd of the error over the
#                   4 experiments (a stopped one keeps its last error)
#   fig10.md        the rows of summary.md
#   (runs and shards: lib.sh's experiment; one run is one string, method
#   and start)
# With WORLD=dynamic (lib.sh): the same in the 3-D MuJoCo cup (cup-sim
# --physics mujoco, data/cup-db-dynamic, whose query is the miss each
# demonstration reaches): the start s0 is the query s0 of the way from the
# short demonstration to the long one, and s in fig10.csv that fraction.
# Usage: sh fig10.sh BIN RESULTS DATA [shard K N | gather FILE...]
set -eu
. "$(dirname "$0")/lib.sh"
STREAMS="rows runs"
prepare() {
  copy_db "$cup_db" db
  cup_demos db
}
plan() {
  for rope in 0.37 0.35; do
    for method in secant fd; do
      i=0
      for s0 in 0.2 0.4 0.6 0.8; do i=$((i + 1)); echo "$rope $method $i $s0"; done
    done
  done
}
run_one() {
  rope=$1 method=$2 i=$3 s0=$4
  log=log-$rope-$method-$i.csv
  manifold-learn -q --db db --target miss=0 --success caught --env "$cup_sim --rope $rope" \
    --method "$method" --start "$(cup_query "$s0")" --log "$log" -o "out-$rope-$method-$i.dmp"
  echo "$rope $method $i $s0 $(meta reached "out-$rope-$method-$i.dmp") $(meta rollouts "out-$rope-$method-$i.dmp")" >> "$out/runs"
  h=$(grep -v '^#' "$log" | head -n 1)
  rows "$log" | awk -F, -v h="$h" -v r="$rope" -v m="$method" -v i="$i" -v s0="$s0" \
    -v p="p.$cup_q" -v q0="$cup_q0" -v q1="$cup_q1" '
    BEGIN { nc = split(h, name, ","); for (c = 1; c <= nc; c++) col[name[c]] = c }
    { printf "%s,%s,%d,%s,%d,%.6f,%d,%.6f,%.6f\n", r, m, i, s0, $1, ($(col[p]) - q0) / (q1 - q0), $(col["caught"]), $(col["miss"]), $(col["error"]) }' >> "$out/rows"
}
gather() {
  { echo "rope,method,experiment,start,rollout,s,caught,miss,error"; cat streams/rows; } > fig10.csv
  cp streams/runs runs
  tail -n +2 fig10.csv | awk -F, "$AWKLIB"'
    { c = $1 "," $2; if (!(c in seen)) { seen[c] = 1; order[++nc] = c }
      i = $3; k = $5; e[c, i, k] = $9; if (k > last[c, i]) last[c, i] = k; if (k > K[c]) K[c] = k; if (i > N[c]) N[c] = i }
    END { print "rope,method,rollout,error_mean,error_sd"
      for (j = 1; j <= nc; j++) { c = order[j]
        for (k = 1; k <= K[c]; k++) { for (i = 1; i <= N[c]; i++) { kk = k <= last[c, i] ? k : last[c, i]; v[i] = e[c, i, kk] }
          printf "%s,%d,%.6f,%.6f\n", c, k, mean(v, N[c]), sd(v, N[c]) } } }' > fig10-mean.csv
  case ${WORLD:-kinematic} in dynamic) mk=fig10-dynamic ;; *) mk=fig10 ;; esac
  awk -v env="$cup_sim" -v mk="$mk" "$AWKLIB"'
    { c = $1 " " $2; n[c]++; if ($5 == 1) { ok[c]++; k[c, ok[c]] = $6 }; all[c] = all[c] (n[c] > 1 ? ", " : "") ($5 == 1 ? $6 : "not caught in " $6) }
    function res(c,   j, v) { for (j = 1; j <= ok[c]; j++) v[j] = k[c, j]
      return sprintf("%d/%d caught; roll-outs per experiment %s (mean %.2f over the caught)", ok[c], n[c], all[c], mean(v, ok[c])) }
    END {
      printf "| Fig. 10 (real robot, simulated here), 0.37 m string, 4 experiments | \"The next experiment was ball-in-a-cup game learning, where it took just 4 trails in average to learn the appropriate policy.\" | secant: %s; fd: %s. The experiments differ by their start s0 = 0.2, 0.4, 0.6, 0.8 only: cup-sim has no noise or seed option | `manifold-learn --db DB --target miss=0 --success caught --start S0 --env '"'"'%s --rope 0.37'"'"'` (`make %s`) |\n", \
        res("0.37 secant"), res("0.37 fd"), env, mk
      printf "| Fig. 10, shortened string 0.35 m, 4 experiments | \"The algorithms succeeded to learn the appropriate action even in the case when we shortened the rope length from 0.37m to 0.35m. In this latter case it took 7 trails to learn the right action.\" | secant: %s; fd: %s | same, `--env '"'"'%s --rope 0.35'"'"'` |\n", \
        res("0.35 secant"), res("0.35 fd"), env }' runs > fig10.md
  publish fig10.csv fig10-mean.csv fig10.md
}
experiment "$@"
