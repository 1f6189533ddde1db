#!/bin/sh
# Stage 1 (the generalization, eq. 6) in the paper's settings and ours, side
# by side: the first throw's error (no learning) over 100 seeded targets
# inside the demonstrations' quadrilateral (quad_targets 2010, those of
# tests/pipeline/first-throws.sh), generalized from the world's database by
#   paper:   --forcing-scale none (eq. 1's forcing term unscaled) and
#            --kernel tricube (the LWR weights of eq. 6, after the paper's
#            reference [5]) with --bandwidth 1.5: the paper names no width,
#            and the tricube kernel's finite reach needs at least 1.2 here
#            (dmp-generalize(1): a query 1.2 bandwidths of 0.5 from every
#            example leaves no weight)
#   ours:    --forcing-scale amplitude (f times g - y0) and --kernel gaussian
#            (dmp-generalize's defaults)
# and the two mixed settings, each thrown by the world's throw-sim
# (WORLD=dynamic: --physics mujoco, data/throw-db-dynamic).
# Writes
#   stage1.csv   forcing, kernel, median, mean, 90th percentile and worst of
#                the first-throw error (m), and how many throws landed
#   stage1.md    the rows of summary.md
# Usage: sh stage1.sh BIN RESULTS DATA
set -eu
. "$(dirname "$0")/lib.sh"
setup "$@"
copy_db "$throw_db" db
quad_targets 2010 100 | awk 'BEGIN { print "# kind=queries"; print "x,y" } { print $2 "," $3 }' > targets.csv
grep -v '^#' targets.csv | tail -n +2 > t.txt
echo "forcing,kernel,median,mean,p90,worst,landed" > stage1.csv
for setting in "none tricube" "none gaussian" "amplitude tricube" "amplitude gaussian"; do
  # shellcheck disable=SC2086 # a setting is two words
  set -- $setting
  h=0.5
  [ "$2" = gaussian ] || h=1.5
  # shellcheck disable=SC2086 # $throw_sim is a command and its options
  dmp-generalize -q --db db --forcing-scale "$1" --kernel "$2" --bandwidth $h targets.csv | dmp-run |
    $throw_sim > landed.csv
  rows landed.csv > l.txt
  [ "$(wc -l < l.txt)" -eq 100 ] || { echo "stage1: $(wc -l < l.txt) throws for 100 targets" >&2; exit 1; }
  paste -d, t.txt l.txt | awk -F, -v f="$1" -v k="$2" "$AWKLIB"'
    { n++; e[n] = sqrt(($4 - $1) ^ 2 + ($5 - $2) ^ 2); if ($3 == 1) landed++ }
    END { printf "%s,%s,%.4f,%.4f,%.4f,%.4f,%d\n", f, k, median(e, n), mean(e, n), quantile(e, n, 0.9), max(e, n), landed }' >> stage1.csv
done
tail -n +2 stage1.csv | awk -F, '
  function cell(i) { return sprintf("median %.3f m, mean %.3f, 90th percentile %.3f, worst %.3f", m[i], a[i], p[i], w[i]) }
  { n++; m[n] = $3; a[n] = $4; p[n] = $5; w[n] = $6 }
  END { printf "| stage 1, the first throw (no learning), 100 targets | the paper'"'"'s eq. (1) forcing term (unscaled) and a tricube LWR kernel | paper (`--forcing-scale none --kernel tricube --bandwidth 1.5`, a width we name): %s; unscaled, gaussian: %s; scaled, tricube (1.5): %s; ours (`--forcing-scale amplitude --kernel gaussian`, the default): %s | `dmp-generalize --db DB --forcing-scale F --kernel K targets.csv \\| dmp-run \\| throw-sim` (`make stage1`) |\n", \
      cell(1), cell(2), cell(3), cell(4) }' > stage1.md
world_md stage1.md
publish stage1.csv stage1.md
