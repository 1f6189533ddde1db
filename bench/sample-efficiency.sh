#!/bin/sh
# Sample efficiency of manifold-learn (issue 5): over 100 seeded random targets
# inside the quadrilateral of the four demonstration targets, with the shipped
# data/throw-db and throw-sim, the roll-outs (and parameter updates) each
# method needs to reach 0.01 m. Prints a table. Usage:
#   sh bench/sample-efficiency.sh [BUILD_DIR]   (default build/release)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/release}
PATH=$build/bin:$PATH
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cp -r "$root/data/throw-db" "$scratch/db"
rm -rf "$scratch/db/cache"
n=${TARGETS:-100}
awk -v n="$n" 'function inside(x, y,   i, j, cx) {
       for (i = 0; i < 4; i++) { j = (i + 1) % 4;
         cx = (px[j] - px[i]) * (y - py[i]) - (py[j] - py[i]) * (x - px[i]); if (cx <= 0) return 0 }
       return 1 }
     BEGIN { srand(2010); split("2 3.5 3.3 1.5", a, " "); split("0 0 0.5 0.5", b, " ");
       for (i = 0; i < 4; i++) { px[i] = a[i + 1]; py[i] = b[i + 1] }
       k = 0; while (k < n) { x = 1.5 + 2 * rand(); y = 0.5 * rand(); if (inside(x, y)) { printf "%.4f %.4f\n", x, y; k++ } } }' > "$scratch/targets"
printf '%-8s %8s %10s %6s %6s %12s %9s\n' method targets rollouts sd max updates failures
for method in const secant fd; do
  while read -r x y; do
    manifold-learn -q --db "$scratch/db" --target "x=$x,y=$y" --env throw-sim --method "$method" -o "$scratch/out"
    sed -n 's/^# \(reached\|rollouts\|updates\)=//p' "$scratch/out" | tr '\n' ' '
    echo
  done < "$scratch/targets" | awk -v m="$method" '{ r = $1; k = $2; u = $3; s += k; ss += k * k; su += u
      if (r != 1) f++; if (k > mx) mx = k }
    END { mu = s / NR; printf "%-8s %8d %10.2f %6.2f %6d %12.2f %9d\n", m, NR, mu, sqrt(ss / NR - mu * mu), mx, su / NR, f }'
done
