#!/bin/sh
# manifold-learn on the shipped throwing database, 12 seeded targets inside the
# demonstrations' quadrilateral: every method reaches 0.01 m on every target;
# on average const needs at most 4 roll-outs, secant at most 3, fd at most 20
# parameter updates (the paper's bars, issue 5). fd (reward only) and secant
# learn the same throw: their landing points agree to within 2 x the precision
# (each is within the precision of the target), and their queries to 0.04.
# (bench/sample-efficiency.sh gives the table over 100 targets.)
set -eu
. "$DMPTK_SOURCE/tests/pipeline/lib.sh"
scratch_with_db throw-db
awk 'function inside(x, y,   i, j, cx) {
       for (i = 0; i < 4; i++) { j = (i + 1) % 4;
         cx = (px[j] - px[i]) * (y - py[i]) - (py[j] - py[i]) * (x - px[i]); if (cx <= 0) return 0 }
       return 1 }
     BEGIN { srand(7); split("2 3.5 3.3 1.5", a, " "); split("0 0 0.5 0.5", b, " ");
       for (i = 0; i < 4; i++) { px[i] = a[i + 1]; py[i] = b[i + 1] }
       k = 0; while (k < 12) { x = 1.5 + 2 * rand(); y = 0.5 * rand(); if (inside(x, y)) { printf "%.4f %.4f\n", x, y; k++ } } }' > targets
fail=0
for method in const secant fd; do
  : > "$method.q"
  while read -r x y; do
    manifold-learn -q --db db --target "x=$x,y=$y" --env throw-sim --method "$method" -o out
    # The learned movement, thrown again: within the precision of the target.
    dmp-run out | throw-sim | grep . | tail -1 | awk -F, -v x="$x" -v y="$y" '{e = sqrt(($2 - x)^2 + ($3 - y)^2); if (!(e <= 0.01)) {print "FAIL: " x "," y ": the learned throw lands " e " m off"; exit 1}}' || fail=1
    landing=$(dmp-run out | throw-sim | grep . | tail -1 | cut -d, -f2,3)
    printf '%s %s %s\n' "$(sed -n 's/^# \(reached\|rollouts\|updates\)=//p' out | tr '\n' ' ')" "$(sed -n 's/^# query=//p' out)" "$landing" >> "$method.q"
  done < targets
  awk -v m="$method" '{ if ($1 != 1) f++; k += $2; u += $3 } END {
      printf "%s: %d targets, %.2f roll-outs and %.2f updates on average, %d failures\n", m, NR, k / NR, u / NR, f
      bad = f > 0 || (m == "const" && k / NR > 4) || (m == "secant" && k / NR > 3) || (m == "fd" && u / NR > 20)
      if (bad) print "FAIL: " m " misses its bar"; exit bad }' "$method.q" || fail=1
done
# fd and secant: the same throw.
paste -d' ' fd.q secant.q | awk '{ split($4, a, ","); split($9, b, ","); d = sqrt((a[1] - b[1])^2 + (a[2] - b[2])^2)
    split($5, p, ","); split($10, r, ","); l = sqrt((p[1] - r[1])^2 + (p[2] - r[2])^2)
    if (d > w) w = d; if (l > v) v = l }
  END { printf "fd vs secant: landing points differ by at most %.4f m, queries by %.4f m\n", v, w; exit !(v <= 0.02 && w <= 0.04) }' || fail=1
exit $fail
