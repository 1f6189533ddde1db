#!/bin/sh
# Reproduction error of each fit method on the shipped demonstrations and two made here:
#   sh bench/fit-accuracy.sh BIN-DIR [DMP-FIT-OPTIONS...]
# For each demonstration, method (lwr, ls, ceres, traj: the default) and basis count (10,
# 25), the worst over the DOFs of rms/range of `dmp-fit --report` (the fitted DMP
# integrated by dmp-run's integrator at the demonstration's times, against the
# demonstration; noisy-5mm also against
# its noise-free truth), and the same over the 0.5 tau after the end (the rest tail every fit
# is given by default: dmp-run --duration 1.5tau against g). Prints two markdown tables; the
# best of each row and basis count is in bold.
set -eu
[ $# -ge 1 ] || { echo "usage: sh bench/fit-accuracy.sh BIN-DIR [DMP-FIT-OPTIONS...]" >&2; exit 2; }
bin=$1
shift  # the rest go to every dmp-fit (e.g. --rest-tail 0)
here=$(cd "$(dirname "$0")" && pwd)
demos=$here/../data/demos
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Own demonstration 1: 3 DOF, 1000 samples over 2 s, minimum-jerk reaches with a sin^2 bump
# and a wave, at rest at both ends.
awk 'BEGIN {
  print "# kind=trajectory"; print "t,x,y,z"
  for (i = 0; i < 1000; i++) {
    t = 2 * i / 999; s = t / 2; m = s^3 * (10 - 15 * s + 6 * s^2); b = sin(3.14159265358979 * s)^2
    x = 0.3 * m + 0.05 * b; y = -0.2 * m + 0.08 * b * sin(6.2831853 * s); z = 0.1 * m * m - 0.04 * b
    printf "%.17g,%.17g,%.17g,%.17g\n", t, x, y, z
  }
}' > "$tmp/own-3dof.csv"
# Own demonstration 2: starts in motion at 2 range/s and ends at rest over tau = 1 s
# (x = 2t - 2t^3 + t^4: x(0) = 0, x'(0) = 2, x(1) = 1, x'(1) = x''(1) = 0), 500 Hz; and a
# second DOF at -1.5 range/s.
awk 'BEGIN {
  print "# kind=trajectory"; print "t,x,y"
  for (i = 0; i <= 500; i++) {
    t = i / 500; x = 2 * t - 2 * t^3 + t^4
    printf "%.17g,%.17g,%.17g\n", t, x, 0.5 - 0.4 * (1.5 * t - 1.5 * t^3 + 0.75 * t^4) / 0.75
  }
}' > "$tmp/own-moving.csv"

worst() {  # stdin: dmp-fit --report; prints the largest rms/range in %
  awk '/%$/ { v = $NF; sub("%", "", v); if (v + 0 > w) w = v + 0 } END { printf "%.4g", w }'
}
tail_error() {  # FILE DMP: the largest over the DOFs of the rms of y - g after tau, % of range
  tau=$(awk -F, '$1 == "tau" { getline; print $1; exit }' "$2")
  "$bin/dmp-run" --duration 1.5tau "$2" | awk -F, -v tau="$tau" -v demo="$1" '
    BEGIN {
      while ((getline line < demo) > 0) {
        if (line ~ /^#/ || line ~ /^t/) continue
        n = split(line, a, ",")
        for (i = 2; i <= n; i++) {
          if (!(i in lo) || a[i] < lo[i]) lo[i] = a[i]
          if (!(i in hi) || a[i] > hi[i]) hi[i] = a[i]
          g[i] = a[i]
        }
      }
    }
    /^#/ || /^t/ { next }
    $1 > tau + 1e-9 { for (i = 2; i <= NF; i++) { s[i] += ($i - g[i])^2; c[i]++ } }
    END {
      for (i in s) { v = 100 * sqrt(s[i] / c[i]) / (hi[i] - lo[i]); if (v > w) w = v }
      printf "%.4g", w
    }'
}

rows="joints-7dof-500hz min-jerk noisy-5mm noisy-5mm@truth overshoot sine-ramp own-3dof own-moving"
header() {
  printf '| %s |' "$1"
  for n in 10 25; do for m in lwr ls ceres traj; do printf ' %s %s |' "$m" "$n"; done; done
  printf '\n|---|'
  for n in 10 25; do for m in lwr ls ceres traj; do printf -- '---|'; done; done
  printf '\n'
}
bold_best() {  # VALUES...: the row's cells, the smallest in bold
  best=$(echo "$@" | tr ' ' '\n' | grep . | sort -g | head -1)
  for v in "$@"; do
    if [ "$v" = "$best" ]; then printf ' **%s** |' "$v"; else printf ' %s |' "$v"; fi
  done
}
header "demonstration (reproduction)" > "$tmp/repro.md"
header "demonstration (0.5 tau after the end)" > "$tmp/tail.md"
for r in $rows; do
  name=${r%@*}
  file=$demos/$name.csv
  [ -f "$file" ] || file=$tmp/$name.csv
  against=
  case $r in *@truth) against="--report-against $demos/$name.truth.csv" ;; esac
  repro="| $r |"
  tails="| $r |"
  for n in 10 25; do
    vals=
    tvals=
    for m in lwr ls ceres traj; do
      # shellcheck disable=SC2086
      v=$("$bin/dmp-fit" "$@" -n "$n" -m "$m" --report $against -o "$tmp/fit.dmp" "$file" 2>&1 |
        worst)
      vals="$vals $v"
      tvals="$tvals $(tail_error "$file" "$tmp/fit.dmp")"
    done
    # shellcheck disable=SC2086
    repro="$repro$(bold_best $vals)"
    # shellcheck disable=SC2086
    tails="$tails$(bold_best $tvals)"
  done
  echo "$repro" >> "$tmp/repro.md"
  case $r in *@truth) ;; *) echo "$tails" >> "$tmp/tail.md" ;; esac
done
cat "$tmp/repro.md"
echo
cat "$tmp/tail.md"
echo
echo "Worst rms/range over the DOFs, in % of the DOF's range, default options otherwise (rest"
echo "tail 0.5 tau, ridge 1e-9); best per row and basis count in bold."
