#!/bin/sh
# First-throw errors of statistical generalization (no learning yet) over 100
# seeded random targets inside the quadrilateral of the four demonstration
# targets: the starting error of the paper's Fig. 2. Prints the distribution;
# fails only if a throw does not land or the median is worse than 0.25 m.
set -eu
db=$DMPTK_SOURCE/data/throw-db
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cd "$scratch"
# Targets: uniform in the bounding box, kept if inside the convex quadrilateral
# (2,0) -> (3.5,0) -> (3.3,0.5) -> (1.5,0.5) (all cross products positive).
awk 'function inside(x, y,   i, j, cx) {
       for (i = 0; i < 4; i++) { j = (i + 1) % 4;
         cx = (px[j] - px[i]) * (y - py[i]) - (py[j] - py[i]) * (x - px[i]); if (cx <= 0) return 0 }
       return 1 }
     BEGIN { srand(2010); split("2 3.5 3.3 1.5", a, " "); split("0 0 0.5 0.5", b, " ");
       for (i = 0; i < 4; i++) { px[i] = a[i + 1]; py[i] = b[i + 1] }
       print "# kind=queries"; print "x,y"; n = 0
       while (n < 100) { x = 1.5 + 2 * rand(); y = 0.5 * rand(); if (inside(x, y)) { printf "%.4f,%.4f\n", x, y; n++ } } }' > targets.csv
dmp-generalize -q --db "$db" targets.csv | dmp-run | throw-sim > landed.csv
grep -v '^#' targets.csv | tail -n +2 > t.txt
grep -v '^#' landed.csv | grep . | tail -n +2 > l.txt
test "$(wc -l < l.txt)" -eq 100 || { echo "FAIL: expected 100 outcomes"; exit 1; }
paste -d, t.txt l.txt | awk -F, '{ if ($3 != 1) bad = 1; print sqrt(($4 - $1)^2 + ($5 - $2)^2) } END { exit bad }' | sort -g > e.txt
awk '{ e[NR] = $1 } END { printf "first-throw error over %d targets: median %.3f m, 90th percentile %.3f m, worst %.3f m\n",
       NR, (e[50] + e[51]) / 2, e[90], e[NR]; exit !((e[50] + e[51]) / 2 < 0.25) }' e.txt
