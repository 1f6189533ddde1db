#!/bin/sh
# Fig. 8: learning to throw on the "real robot": the simulated 120 Hz camera
# (5 mm noise, 5 % outliers), the tracker and 0.002 rad of joint
# repeatability, as tests/pipeline/manifold-noise.sh:
#   --env 'throw-sim --camera 120 --noise 0.005 --outliers 0.05
#          --repeatability 0.002 --seed I | track-ball'
# over 20 experiments I = 1..20 (the test's seeded targets), learned from a
# copy of data/throw-db by manifold-learn --method secant and const, to the
# paper's real-robot precision 0.05 m and, beyond it, to 0.01 m. The error
# the learner sees is the tracker's; the true error of a roll-out is that of
# its query thrown again without noise (as the test does for the result).
# At every roll-out: the learner's best roll-out so far by its (measured)
# error, which it would return; a run that has stopped keeps its last.
# Writes
#   fig8.csv       precision, method, rollout, mean and sd over the 20 runs
#                  of the measured and of the true error
#   fig8-runs.csv  one row per run: precision, method, experiment, target,
#                  reached, roll-outs, measured and true error of the result
#   fig8.md        the rows of summary.md
#   (runs and shards: lib.sh's experiment; one run is one precision, method
#   and experiment)
# In the dynamic world (WORLD=dynamic) the noise is that of the issue's
# "real robot": the camera and tracker as above, the 0.002 rad offset of
# each joint's encoder (controller noise) and a release jitter of 2 ms
# (throw-sim --gripper-jitter 0.002; together about 0.015 m RMS of landing
# per throw), to 0.05 m and to 0.02 m, each method also with --repeats 3
# (method secant-r3, const-r3: each query thrown 3 times, the mean learned
# from; its roll-outs count every throw; its curve starts at roll-out 3,
# the first mean). The measured error of a repeated run's roll-out is its
# movement's mean_error, known at the movement's last throw.
# Usage: sh fig8.sh BIN RESULTS DATA [shard K N | gather FILE...]
set -eu
. "$(dirname "$0")/lib.sh"
STREAMS="all"
prepare() {
  copy_db "$throw_db" db
  awk 'BEGIN { srand(11); k = 0; while (k < 20) { x = 2.0 + 1.3 * rand(); y = 0.05 + 0.4 * rand(); k++; printf "%d %.4f %.4f\n", k, x, y } }' > targets
}
if [ "${WORLD:-kinematic}" = dynamic ]; then
  PRECISIONS="0.05 0.02" METHODS="secant const secant-r3 const-r3" JITTER="--gripper-jitter 0.002"
else
  PRECISIONS="0.05 0.01" METHODS="secant const" JITTER=""
fi
plan() {
  for precision in $PRECISIONS; do
    for method in $METHODS; do
      while read -r i x y; do echo "$precision $method $i $x $y"; done < targets
    done
  done
}
run_one() {
  precision=$1 method=$2 i=$3 x=$4 y=$5
  log=log-$precision-$method-$i.csv
  case $method in *-r*) n=${method#*-r} ;; *) n=1 ;; esac
  # shellcheck disable=SC2086 # JITTER is a list of words
  manifold-learn -q --db db --target "x=$x,y=$y" --precision "$precision" --method "${method%-r*}" \
    --repeats "$n" \
    --env "$throw_sim --camera 120 --noise 0.005 --outliers 0.05 --repeatability 0.002 $JITTER --seed $i | track-ball" \
    --log "$log" -o "out-$precision-$method-$i.dmp"
  r=$(meta reached "out-$precision-$method-$i.dmp")
  if [ "$n" = 1 ]; then
    rows "$log" | awk -F, -v p="$precision" -v m="$method" -v i="$i" -v x="$x" -v y="$y" -v r="$r" \
      -v c="$(column error "$log")" '{ print p, m, i, x, y, r, $1, $2, $3, $c }' >> "$out/all"
  else  # the mean's error at a movement's last throw (or the run's last), else 1e9: not yet known
    rows "$log" | awk -F, -v p="$precision" -v m="$method" -v i="$i" -v x="$x" -v y="$y" -v r="$r" \
      -v c="$(column mean_error "$log")" -v rc="$(column repeat "$log")" -v n="$n" \
      -v last="$(rows "$log" | wc -l)" \
      '{ print p, m, i, x, y, r, $1, $2, $3, ($rc == n || NR == last) ? $c : 1e9 }' >> "$out/all"
  fi
}
gather() {
  cp streams/all all
  # The true error of every roll-out's query, thrown without noise.
  awk 'BEGIN { print "# kind=queries"; print "x,y" } { print $8 "," $9 }' all > queries.csv
  dmp-generalize -q --db db queries.csv | dmp-run | $throw_sim > true.csv
  rows true.csv | cut -d, -f2,3 | tr , ' ' > t.txt
  [ "$(wc -l < t.txt)" -eq "$(wc -l < all)" ] || { echo "fig8: $(wc -l < t.txt) outcomes for $(wc -l < all) roll-outs" >&2; exit 1; }
  paste -d ' ' all t.txt | awk '{ print $0, sqrt(($11 - $4) ^ 2 + ($12 - $5) ^ 2) }' > joined
  # Per run: the best so far (measured), and its true error.
  awk '{ key = $1 " " $2 " " $3; k = $7; e = $10; t = $13
         if (k == 1 || e < be[key]) { be[key] = e; bt[key] = t }
         if (be[key] < 1e9) print $1, $2, $3, k, be[key], bt[key] }' joined > curves
  awk "$AWKLIB"'
    { c = $1 "," $2; if (!(c in seen)) { seen[c] = 1; order[++nc] = c }
      i = $3; k = $4; e[c, i, k] = $5; t[c, i, k] = $6; if (k > last[c, i]) last[c, i] = k; if (k > K[c]) K[c] = k; if (i > N) N = i
      if (!((c, i) in first)) { first[c, i] = k; if (k > K0[c]) K0[c] = k } }
    END { print "precision,method,rollout,measured_mean,measured_sd,true_mean,true_sd"
      for (j = 1; j <= nc; j++) { c = order[j]
        for (k = K0[c]; k <= K[c]; k++) {
          for (i = 1; i <= N; i++) { kk = k <= last[c, i] ? k : last[c, i]; ve[i] = e[c, i, kk]; vt[i] = t[c, i, kk] }
          printf "%s,%d,%.6f,%.6f,%.6f,%.6f\n", c, k, mean(ve, N), sd(ve, N), mean(vt, N), sd(vt, N) } } }' curves > fig8.csv
  # joined: precision method experiment x y reached rollout p.x p.y error landing.x landing.y true_error
  awk 'BEGIN { print "precision,method,experiment,x,y,reached,rollouts,measured_error,true_error" }
    { key = $1 " " $2 " " $3; if (!(key in k)) order[++m] = key
      if (!(key in k) || $10 < be[key]) { be[key] = $10; bt[key] = $13 }
      k[key] = $7; head[key] = $1 "," $2 "," $3 "," $4 "," $5 "," $6 }
    END { for (j = 1; j <= m; j++) { key = order[j]; printf "%s,%d,%.6f,%.6f\n", head[key], k[key], be[key], bt[key] } }' joined > fig8-runs.csv
  [ "${WORLD:-kinematic}" = dynamic ] || tail -n +2 fig8-runs.csv | awk -F, "$AWKLIB"'
    { c = $1 " " $2; n[c]++; k[c, n[c]] = $7; t[c, n[c]] = $9; if ($6 != 1) f[c]++ }
    function res(c,   j, vk, vt) { for (j = 1; j <= n[c]; j++) { vk[j] = k[c, j]; vt[j] = t[c, j] }
      mk[c] = mean(vk, n[c])
      split(c, cm, " ")
      return sprintf("%s: %d/%d reached after %.2f ± %.2f roll-outs (max %d); true error of the result %.3f ± %.3f m (worst %.3f)", \
        cm[2], n[c] - f[c], n[c], mean(vk, n[c]), sd(vk, n[c]), max(vk, n[c]), mean(vt, n[c]), sd(vt, n[c]), max(vt, n[c])) }
    END { a = res("0.05 secant"); b = res("0.05 const")
      printf "| Fig. 8 (real robot, simulated here) | \"we could only reach the precision of 0.05 m in ball-throwing. For this precision, learning on the manifold of training movements was sufficient.\" \"We can see that the robot learns to hit the target in 4 roll-outs on the average.\" (20 experiments) | to 0.05 m (measured by the tracker), 20 experiments: %s; %s%s | `manifold-learn --db DB --target x=X,y=Y --precision 0.05 --method secant --env '"'"'throw-sim --camera 120 --noise 0.005 --outliers 0.05 --repeatability 0.002 --seed I \\| track-ball'"'"'` (`make fig8`) |\n", \
        a, b, \
        (mk["0.05 secant"] < 4 && mk["0.05 const"] < 4 ? ". Fewer roll-outs than the paper'"'"'s 4: our simulated noise is milder than its robot'"'"'s, and the first throw is often already within 0.05 m" : "")
      printf "| Fig. 8, beyond the paper: 0.01 m under the same noise | (the paper: only 0.05 m could be reached) | %s; %s | same, `--precision 0.01` |\n", \
        res("0.01 secant"), res("0.01 const") }' > fig8.md
  [ "${WORLD:-kinematic}" != dynamic ] || tail -n +2 fig8-runs.csv | awk -F, "$AWKLIB"'
    { c = $1 " " $2; n[c]++; k[c, n[c]] = $7; t[c, n[c]] = $9; if ($6 != 1) f[c]++ }
    function res(c,   j, vk, vt) { for (j = 1; j <= n[c]; j++) { vk[j] = k[c, j]; vt[j] = t[c, j] }
      split(c, cm, " ")
      return sprintf("%s %d/%d reached after %.2f ± %.2f roll-outs (max %d), true error %.3f ± %.3f m (worst %.3f)", \
        cm[2], n[c] - f[c], n[c], mean(vk, n[c]), sd(vk, n[c]), max(vk, n[c]), mean(vt, n[c]), sd(vt, n[c]), max(vt, n[c])) }
    function row(p) {
      printf "| Fig. 8, dynamic world: camera, tracker, 0.002 rad encoder offset and 2 ms release jitter, to %s m | %s | 20 experiments: %s; %s; with `--repeats 3` (every query thrown 3 times, each throw a roll-out): %s; %s | `manifold-learn --db DB --target x=X,y=Y --precision %s --method secant [--repeats 3] --env '"'"'throw-sim --camera 120 --noise 0.005 --outliers 0.05 --repeatability 0.002 --gripper-jitter 0.002 --seed I \\| track-ball'"'"'` (`make fig8`) |\n", \
        p, p == "0.05" ? "\"we could only reach the precision of 0.05 m in ball-throwing\"; 4 roll-outs on average (20 experiments)" : "(the paper: only 0.05 m could be reached)", \
        res(p " secant"), res(p " const"), res(p " secant-r3"), res(p " const-r3"), p }
    END { row("0.05"); row("0.02") }' > fig8.md
  world_md fig8.md
  publish fig8.csv fig8-runs.csv fig8.md
}
experiment "$@"
