#!/bin/sh
# The inclination task (issue 6, the paper's Fig. 4): over N seeded random
# targets (x, y) inside the quadrilateral of the four demonstration targets,
# an impact angle ANGLE_OFFSET rad (default -0.05: steeper) from the angle of
# the stage-2 throw there (which the manifold of the demonstrations cannot
# change: for each (x, y) it holds one throw); ANGLE_OFFSET=LO:HI draws each
# target's offset uniformly from [LO, HI] (seeded, 2013). Learned with 10 basis
# functions per joint (34 parameters: w, g, tau of s1, s2, e1), by the RUNS
# (default "power:stage2 power:demo cmaes:stage2"), METHOD:START each:
#   power:stage2  PoWER started from manifold-learn's result for (x, y),
#   power:demo    PoWER started from the nearest demonstration (dmp-fit),
#   cmaes:stage2  CMA-ES from the stage-2 result, at the same budget,
#   model:stage2  the model-based local step (power-learn --method model),
# with --seed i for target i. WORLD=dynamic runs them in the dynamic world
# (throw-sim --physics mujoco, its database data/throw-db-dynamic) instead of
# the kinematic one. Prints, per learner, the roll-outs needed to reach 0.01 m
# and 1 degree (both at once, on one roll-out), the runs that did not, and the
# best error so far (position, angle) against roll-outs, mean and standard
# deviation over the runs. With KEEP=DIR the per-run results stay in DIR
# (result-METHOD:START-i), and the summary is over all of DIR's: a second
# call with other RUNS and the same KEEP adds its learners to the table. Usage:
#   sh bench/inclination.sh [BUILD_DIR]   (default build/release)
# Environment: TARGETS (100), BUDGET (3000 roll-outs), JOBS (2), ANGLE_OFFSET,
# ANGLE_WEIGHT (16), SIGMA (w=0.05,g=0.01,tau=0.01), WORLD (kinematic), RUNS,
# KEEP, MODEL (extra options of the model runs; bench/README.md measured
# MODEL='--broyden --directions 3 --shrink 0.125').
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/release}
PATH=$build/bin:$PATH
export PATH
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
case ${WORLD:-kinematic} in
  kinematic) db=throw-db sim=throw-sim ;;
  dynamic) db=throw-db-dynamic sim='throw-sim --physics mujoco' ;;
  *) echo "inclination.sh: WORLD must be kinematic or dynamic" >&2; exit 2 ;;
esac
cp -r "$root/data/$db" "$scratch/db"
rm -rf "$scratch/db/cache"
n=${TARGETS:-100}
budget=${BUDGET:-3000}
offset=${ANGLE_OFFSET:--0.05}
runs=${RUNS:-power:stage2 power:demo cmaes:stage2}
model=${MODEL:-}
results=${KEEP:-$scratch/results}
mkdir -p "$results"
# The learners' settings (see power-learn(1)): the angle weighs 16 (1 degree
# as 0.07 m: the hard direction gets the selection pressure), a sharp reward,
# exploration half the default; stop at 0.01 m and 1 degree.
weight=${ANGLE_WEIGHT:-16}
sigma=${SIGMA:-w=0.05,g=0.01,tau=0.01}
learn="--weights angle=$weight --reward-scale 0.002 --sigma $sigma --tolerance x+y=0.01,angle=0.0174533 --max-rollouts $budget"
awk -v n="$n" 'function inside(x, y,   i, j, cx) {
       for (i = 0; i < 4; i++) { j = (i + 1) % 4;
         cx = (px[j] - px[i]) * (y - py[i]) - (py[j] - py[i]) * (x - px[i]); if (cx <= 0) return 0 }
       return 1 }
     BEGIN { srand(2012); split("2 3.5 3.3 1.5", a, " "); split("0 0 0.5 0.5", b, " ");
       for (i = 0; i < 4; i++) { px[i] = a[i + 1]; py[i] = b[i + 1] }
       k = 0; while (k < n) { x = 1.6 + 1.8 * rand(); y = 0.05 + 0.4 * rand(); if (inside(x, y)) { k++; printf "%d %.4f %.4f\n", k, x, y } } }' > "$scratch/targets"
# Each target's angle offset: ANGLE_OFFSET, or drawn from LO:HI (its own seed, so that the
# targets' (x, y) stay those of a fixed offset).
awk -v o="$offset" -v n="$n" 'BEGIN { srand(2013); k = split(o, r, ":")
  for (i = 1; i <= n; i++) { u = rand(); printf "%.6f\n", k == 2 ? r[1] + (r[2] - r[1]) * u : o } }' |
  paste -d ' ' "$scratch/targets" - > "$scratch/targets.o" && mv "$scratch/targets.o" "$scratch/targets"
# The stage-2 results first (they share the database's cache).
while read -r i x y o; do
  manifold-learn -q --db "$scratch/db" --basis 10 --target "x=$x,y=$y" --env "$sim" -o "$scratch/stage2-$i.dmp"
done < "$scratch/targets"

one_target() {  # i x y o: the RUNS' learning runs, a file each: learner rollouts-to-goal, then best errors at checkpoints
  i=$1 x=$2 y=$3 o=$4 s=$scratch
  angle=$(dmp-run < "$s/stage2-$i.dmp" | $sim | awk -F, 'NR == 3 { print $4 }')
  a=$(awk -v a="$angle" -v o="$o" 'BEGIN { printf "%.6f", a + o }')
  nearest=$(awk -F, -v x="$x" -v y="$y" '/^[0-9]/ { d = ($2 - x) ^ 2 + ($3 - y) ^ 2; if (best == "" || d < best) { best = d; id = $1 } }
                                          END { print id }' "$s/db/index.csv")
  dmp-fit --method ls --basis 10 < "$s/db/examples/$nearest.csv" > "$s/demo-$i.dmp"
  for run in $runs; do
    method=${run%%:*} start=${run#*:} extra=
    [ "$method" = model ] && extra=$model
    # shellcheck disable=SC2086
    power-learn -q $learn $extra --seed "$i" --method "$method" --target "x=$x,y=$y,angle=$a" --env "$sim" \
      --log "$s/log-$run-$i.csv" -o "$s/out-$run-$i.dmp" < "$s/$start-$i.dmp"
    awk -F, -v run="$run" -v tx="$x" -v ty="$y" -v ta="$a" -v budget="$budget" '
      /^#/ { next }
      $1 == "rollout" { for (c = 1; c <= NF; c++) col[$c] = c; next }
      { k = $1; p = sqrt(($(col["x"]) - tx) ^ 2 + ($(col["y"]) - ty) ^ 2); q = $(col["angle"]) - ta; q = q < 0 ? -q : q
        if (k == 1 || p < bp) bp = p; if (k == 1 || q < bq) bq = q
        if (goal == "" && p <= 0.01 && q <= 0.0174533) goal = k
        e = sqrt(p * p + q * q); if (k == 1 || e < be) { be = e; bep = p; beq = q }
        ep[k] = bep; eq[k] = beq; last = k }
      END { printf "%s %s", run, goal == "" ? "-" : goal
        for (j = 1; j <= budget; j++) if (j == 1 || j == 10 || j == 30 || j == 100 || j == 300 || j == 1000 || j == 2000 || j == budget) {
          m = j <= last ? j : last; printf " %.6f %.6f", ep[m], eq[m] }
        printf "\n" }' "$s/log-$run-$i.csv" > "$results/result-$run-$i"
  done
}
export scratch learn budget sim runs model results
while read -r i x y o; do echo "$i $x $y $o"; done < "$scratch/targets" |
  xargs -P "${JOBS:-2}" -L 1 sh -c "$(sed -n '/^one_target() {/,/^}/p' "$0"); one_target \"\$@\"" one
awk -v budget="$budget" '
  { t = FILENAME; sub(/.*-/, "", t); reached[$1, t] = $2 != "-"; target[t] = 1 }
  { run = $1; runs[run]++; if ($2 != "-") { g = $2; s[run] += g; ss[run] += g * g; ok[run]++; v[run, ok[run]] = g }
    for (c = 0; c < 8; c++) { p = $(3 + 2 * c); q = $(4 + 2 * c); sp[run, c] += p; ssp[run, c] += p * p; sq[run, c] += q; ssq[run, c] += q * q } }
  function sd(s2, s1, n) { return n > 1 ? sqrt((s2 - s1 * s1 / n) / (n - 1)) : 0 }
  END {
    printf "roll-outs to 0.01 m and 1 deg (runs that reached it):\n"
    printf "%-14s %5s %8s %9s %8s %8s %s\n", "learner", "runs", "reached", "mean", "sd", "median", "  not reached where power:stage2 did"

    for (run in runs) { n = ok[run]
      # median by insertion sort
      for (a = 1; a <= n; a++) w[a] = v[run, a]
      for (a = 2; a <= n; a++) { t = w[a]; for (b = a - 1; b >= 1 && w[b] > t; b--) w[b + 1] = w[b]; w[b + 1] = t }
      med = n ? (n % 2 ? w[(n + 1) / 2] : (w[n / 2] + w[n / 2 + 1]) / 2) : 0
      lost = 0; for (t in target) if (reached["power:stage2", t] && !reached[run, t]) lost++
      printf "%-14s %5d %8d %9.1f %8.1f %8.1f %6d\n", run, runs[run], n, n ? s[run] / n : 0, sd(ss[run], s[run], n), med, lost }
    split("1 10 30 100 300 1000 2000 " budget, at, " ")
    printf "\nbest error so far (position m, angle deg), mean +- sd:\n%-14s", "roll-outs"
    for (c = 1; c <= 8; c++) printf " %17d", at[c]; printf "\n"
    for (run in runs) { n = runs[run]; printf "%-14s", run " m"
      for (c = 0; c < 8; c++) printf " %8.4f+-%-7.4f", sp[run, c] / n, sd(ssp[run, c], sp[run, c], n); printf "\n%-14s", run " deg"
      for (c = 0; c < 8; c++) printf " %8.3f+-%-7.3f", sq[run, c] / n * 57.29578, sd(ssq[run, c], sq[run, c], n) * 57.29578; printf "\n" }
  }' "$results"/result-*
